#pragma once
// Errors in the manner of OpenFOAM's FOAM FATAL ERROR / FOAM FATAL IO ERROR.
// They are thrown as exceptions so that the library never exits by itself;
// applications catch them in runApplication() (argList.H), print them and
// return exit status 1, and tests can assert on their contents.
#include <ostream>
#include <stdexcept>
#include <string>

namespace sph
{

class FatalError : public std::runtime_error
{
public:
    explicit FatalError(const std::string& message);

    const std::string& message() const { return message_; }

    // Full text as printed to the terminal, banner lines included.
    virtual std::string report() const;

private:
    std::string message_;
};

// An error in an input file: names the file, the line and the keyword.
class FatalIOError : public FatalError
{
public:
    FatalIOError(const std::string& message, const std::string& file, int line,
                 const std::string& keyword);

    const std::string& file() const { return file_; }
    int line() const { return line_; }
    const std::string& keyword() const { return keyword_; }

    std::string report() const override;

private:
    std::string file_;
    int line_;
    std::string keyword_;
};

// Prints any exception in the FOAM FATAL format.
void printFatal(std::ostream& os, const std::exception& e);

} // namespace sph
