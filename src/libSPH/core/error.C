#include "error.H"

#include <sstream>

namespace sph
{

static std::string ioWhat(const std::string& message, const std::string& file, int line,
                          const std::string& keyword)
{
    std::ostringstream os;
    os << message << " [file: " << file << ", line " << line;
    if (!keyword.empty())
    {
        os << ", keyword: " << keyword;
    }
    os << ']';
    return os.str();
}

FatalError::FatalError(const std::string& message)
    : std::runtime_error(message), message_(message)
{
}

std::string FatalError::report() const
{
    return "\n--> FOAM FATAL ERROR:\n" + message_ + "\n\nFOAM exiting\n";
}

FatalIOError::FatalIOError(const std::string& message, const std::string& file, int line,
                           const std::string& keyword)
    : FatalError(message), file_(file), line_(line), keyword_(keyword)
{
    // what() carries the location too, so that a plain catch still shows it.
    static_cast<std::runtime_error&>(*this) = std::runtime_error(ioWhat(message, file, line, keyword));
}

std::string FatalIOError::report() const
{
    std::ostringstream os;
    os << "\n--> FOAM FATAL IO ERROR:\n" << message() << "\n\n"
       << "file: " << file_ << " at line " << line_ << ".\n";
    if (!keyword_.empty())
    {
        os << "keyword: " << keyword_ << '\n';
    }
    os << "\nFOAM exiting\n";
    return os.str();
}

void printFatal(std::ostream& os, const std::exception& e)
{
    if (auto* f = dynamic_cast<const FatalError*>(&e))
    {
        os << f->report();
    }
    else
    {
        os << "\n--> FOAM FATAL ERROR:\n" << e.what() << "\n\nFOAM exiting\n";
    }
    os.flush();
}

} // namespace sph
