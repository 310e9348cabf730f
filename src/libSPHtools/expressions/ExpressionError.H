#pragma once
// The error thrown for a bad initial-condition expression. It carries the
// expression text and the column separately so that dictionary code can add
// the file, line and keyword without parsing what().
#include <stdexcept>
#include <string>

namespace sph
{

class ExpressionError : public std::runtime_error
{
public:
    // position: 0-based column in the expression as muparser counts it, or
    // -1 when the error has no place (empty text, bad constant name, ...).
    ExpressionError(const std::string& expression, int position, const std::string& message)
    :
        std::runtime_error(compose(expression, position, message)),
        expression_(expression),
        position_(position),
        message_(message)
    {}

    const std::string& expression() const { return expression_; }
    int position() const { return position_; }
    // The bare message, without the "in expression" prefix.
    const std::string& message() const { return message_; }

private:
    static std::string compose(const std::string& expression, int position, const std::string& message)
    {
        std::string s = "in expression \"" + expression + "\": " + message;
        // muparser names the position in most messages but not all of them
        // ("Missing parenthesis"): add it only where it is missing.
        if (position >= 0 && message.find("position") == std::string::npos)
        {
            s += " (at position " + std::to_string(position) + ")";
        }
        return s;
    }

    std::string expression_;
    int position_;
    std::string message_;
};

} // namespace sph
