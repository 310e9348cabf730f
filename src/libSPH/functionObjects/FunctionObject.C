#include "FunctionObject.H"
#include "SetsFunctionObject.H"
#include "SteadyStateFunctionObject.H"
#include "error.H"

#include <algorithm>

namespace sph
{

const std::vector<std::string>& functionObjectTypes()
{
    static const std::vector<std::string> t{"sets", "steadyState"};
    return t;
}

std::vector<std::unique_ptr<FunctionObject>> makeFunctionObjects(const Dictionary& controlDict)
{
    std::vector<std::unique_ptr<FunctionObject>> list;
    if (!controlDict.found("functions"))
    {
        return list;
    }
    const Dictionary& functions = controlDict.subDict("functions");
    for (const Entry& e : functions.entries())
    {
        if (!e.isDict())
        {
            functions.fatal(e.keyword(), "Entry '" + e.keyword() + "' in the functions of " + controlDict.name()
                                             + " must be a dictionary { type ...; }");
        }
        functions.markUsed(e.keyword());  // walked, not looked up: not a typo
        const Dictionary& d = e.dict();
        const std::string type = d.get<std::string>("type");
        const auto& valid = functionObjectTypes();
        if (std::find(valid.begin(), valid.end(), type) == valid.end())
        {
            std::string names;
            for (const auto& v : valid)
            {
                names += "    " + v + "\n";
            }
            d.fatal("type", "Unknown function object type '" + type + "' for function " + e.keyword()
                                + "\n\nValid function object types are :\n" + std::to_string(valid.size()) + "\n(\n"
                                + names + ")");
        }
        // Read even when disabled, so that a disabled entry is still checked.
        std::unique_ptr<FunctionObject> fo;
        if (type == "steadyState")
        {
            fo = std::make_unique<SteadyStateFunctionObject>(e.keyword(), d);
        }
        else
        {
            fo = std::make_unique<SetsFunctionObject>(e.keyword(), d);
        }
        if (d.getOrDefault<bool>("enabled", true))
        {
            list.push_back(std::move(fo));
        }
    }
    return list;
}

} // namespace sph
