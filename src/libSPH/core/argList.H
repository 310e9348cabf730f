#pragma once
// Command-line options in OpenFOAM's manner (-case DIR, -help, -time,
// -latestTime, -dry-run, ...), the banner, and runApplication(), which runs
// an application's body and turns every error into a FOAM FATAL message and
// exit status 1.
#include "timeSelection.H"

#include <functional>
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace sph
{

class ArgList
{
public:
    ArgList(std::string executable, std::string synopsis);

    // An option that takes a value (argName names it in -help) or none.
    void addOption(const std::string& name, const std::string& argName, const std::string& help);
    void addBoolOption(const std::string& name, const std::string& help);
    // -time RANGES, -latestTime, -noZero
    void addTimeOptions();

    // Parses argv. Returns false when -help was asked for (help printed).
    // A bad option is a FatalError listing the valid ones.
    bool parse(int argc, char** argv);

    bool found(const std::string& name) const { return values_.count(name) > 0; }
    const std::string& option(const std::string& name) const;
    double optionScalar(const std::string& name) const;

    const std::string& caseDir() const { return caseDir_; }      // absolute
    const std::string& caseName() const { return caseName_; }    // as given
    bool dryRun() const { return found("dry-run"); }
    const std::string& executable() const { return executable_; }
    const std::string& commandLine() const { return commandLine_; }

    // Path inside the case: path("system/controlDict").
    std::string path(const std::string& relative) const { return caseDir_ + "/" + relative; }

    // Time directories chosen by -time/-latestTime/-noZero (all when none given).
    std::vector<TimeDir> selectedTimes() const;

    void printBanner(std::ostream& os) const;
    void printHelp(std::ostream& os) const;

private:
    struct Option
    {
        std::string argName;  // empty: a switch
        std::string help;
    };

    std::string executable_;
    std::string synopsis_;
    std::map<std::string, Option> options_;
    std::vector<std::string> order_;
    std::map<std::string, std::string> values_;
    std::string caseDir_;
    std::string caseName_ = ".";
    std::string commandLine_;
    std::string threadNote_;  // why nThreads differs from OpenMP's default
};

// Runs body(args) after parsing; catches every error, prints it in the FOAM
// FATAL format and returns 1. Returns body's status otherwise.
int runApplication(ArgList& args, int argc, char** argv, const std::function<int(ArgList&)>& body);

// The version, and the commit this build comes from.
const char* projectVersion();
const char* buildCommit();

} // namespace sph
