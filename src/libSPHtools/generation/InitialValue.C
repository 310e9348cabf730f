#include "generation/InitialValue.H"
#include "expressions/ExpressionError.H"
#include "numberFormat.H"

namespace sph
{

std::shared_ptr<Expression> expressionFromEntry(const Dictionary& dict, const std::string& key, int nResults)
{
    const std::string text = dict.get<std::string>(key);
    std::shared_ptr<Expression> e;
    try
    {
        e = std::make_shared<Expression>(text);
    }
    catch (const ExpressionError& err)
    {
        dict.fatal(key, std::string("Bad expression for '") + key + "': " + err.what());
    }
    if (e->nResults() != nResults)
    {
        dict.fatal(key, "Expression \"" + text + "\" for '" + key + "' gives " + std::to_string(e->nResults())
                            + " values, " + std::to_string(nResults) + " expected");
    }
    return e;
}

ScalarInitialValue::ScalarInitialValue(const Dictionary& dict, const std::string& key, double deflt)
    : value_(deflt)
{
    const Entry* e = dict.findEntry(key);
    if (!e)
    {
        return;
    }
    if (!e->isDict() && e->tokens().size() == 1 && e->tokens()[0].isString())
    {
        expr_ = expressionFromEntry(dict, key, 1);
    }
    else
    {
        value_ = dict.get<double>(key);
    }
}

std::string ScalarInitialValue::describe() const
{
    return expr_ ? "\"" + expr_->text() + "\"" : std::to_string(value_);
}

VectorInitialValue::VectorInitialValue(const Dictionary& dict, const std::string& key, const Vector& deflt)
    : value_(deflt)
{
    const Entry* e = dict.findEntry(key);
    if (!e)
    {
        return;
    }
    given_ = true;
    const auto& t = e->isDict() ? std::vector<Token>() : e->tokens();
    if (t.size() == 1 && t[0].isString())
    {
        single_ = expressionFromEntry(dict, key, 3);
        return;
    }
    if (t.size() == 5 && t[0].isPunct('(') && (t[1].isString() || t[2].isString() || t[3].isString()))
    {
        // ("ux" "uy" "uz"): numbers and strings may be mixed.
        for (int i = 1; i <= 3; ++i)
        {
            Dictionary one(dict.name());
            one.set(Entry(key, {t[static_cast<std::size_t>(i)]}, t[static_cast<std::size_t>(i)].file,
                          t[static_cast<std::size_t>(i)].line));
            if (t[static_cast<std::size_t>(i)].isString())
            {
                expr_.push_back(expressionFromEntry(one, key, 1));
            }
            else
            {
                const double v = one.get<double>(key);
                expr_.push_back(std::make_shared<Expression>(formatScalar(v)));
            }
        }
        return;
    }
    value_ = dict.get<Vector>(key);
}

Vector VectorInitialValue::operator()(const Vector& x) const
{
    if (single_)
    {
        double v[3];
        single_->evaluate(x, 0, v, 3);
        return {v[0], v[1], v[2]};
    }
    if (!expr_.empty())
    {
        return {expr_[0]->value(x, 0), expr_[1]->value(x, 0), expr_[2]->value(x, 0)};
    }
    return value_;
}

std::string VectorInitialValue::describe() const
{
    if (single_)
    {
        return "\"" + single_->text() + "\"";
    }
    if (!expr_.empty())
    {
        return "(\"" + expr_[0]->text() + "\" \"" + expr_[1]->text() + "\" \"" + expr_[2]->text() + "\")";
    }
    return "(" + std::to_string(value_.x) + " " + std::to_string(value_.y) + " " + std::to_string(value_.z) + ")";
}

} // namespace sph
