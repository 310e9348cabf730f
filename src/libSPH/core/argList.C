#include "argList.H"
#include "cpuQuota.H"
#include "error.H"
#include "fileOps.H"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <iomanip>
#include <iostream>
#include <omp.h>
#include <sstream>
#include <unistd.h>

#ifndef SPH_VERSION
#define SPH_VERSION "unknown"
#endif
#include "sphGitCommit.H"  // generated at build time (cmake/gitCommit.cmake)

namespace sph
{

const char* projectVersion() { return SPH_VERSION; }
const char* buildCommit() { return SPH_GIT_COMMIT; }

ArgList::ArgList(std::string executable, std::string synopsis)
    : executable_(std::move(executable)), synopsis_(std::move(synopsis))
{
    addOption("case", "dir", "Case directory (default: the current directory)");
    addBoolOption("dry-run", "Read and check every input, print the resolved settings, write nothing");
    addBoolOption("help", "Print this usage and exit");
}

void ArgList::addOption(const std::string& name, const std::string& argName, const std::string& help)
{
    if (!options_.count(name))
    {
        order_.push_back(name);
    }
    options_[name] = Option{argName, help};
}

void ArgList::addBoolOption(const std::string& name, const std::string& help)
{
    addOption(name, "", help);
}

void ArgList::addTimeOptions()
{
    addOption("time", "ranges", "Times to process, e.g. '0.1', '0:0.5', '1,2,3:' (comma-separated values and ranges)");
    addBoolOption("latestTime", "Process only the latest time directory");
    addBoolOption("noZero", "Exclude the 0 directory");
}

bool ArgList::parse(int argc, char** argv)
{
    commandLine_ = executable_;
    for (int i = 1; i < argc; ++i)
    {
        commandLine_ += std::string(" ") + argv[i];
    }
    for (int i = 1; i < argc; ++i)
    {
        std::string a = argv[i];
        if (a.size() > 1 && a[0] == '-' && a[1] == '-')
        {
            a = a.substr(1);  // accept --help as well as -help
        }
        if (a.empty() || a[0] != '-')
        {
            throw FatalError("Unexpected argument '" + a + "' for " + executable_ + ". Use -help for the options.");
        }
        const std::string name = a.substr(1);
        const auto it = options_.find(name);
        if (it == options_.end())
        {
            std::string valid;
            for (const auto& o : order_)
            {
                valid += " -" + o;
            }
            throw FatalError("Unknown option '" + a + "' for " + executable_ + ".\nValid options:" + valid);
        }
        if (it->second.argName.empty())
        {
            values_[name] = "";
        }
        else
        {
            if (i + 1 >= argc)
            {
                throw FatalError("Option '" + a + "' needs a value <" + it->second.argName + ">");
            }
            values_[name] = argv[++i];
        }
    }
    if (found("help"))
    {
        printHelp(std::cout);
        return false;
    }
    caseName_ = found("case") ? values_["case"] : ".";
    caseDir_ = absolutePath(caseName_);
    if (!isDirectory(caseDir_))
    {
        throw FatalError("Case directory \"" + caseName_ + "\" does not exist");
    }
    // #include "<case>/..." and $FOAM_CASE in dictionaries resolve against it.
    ::setenv("FOAM_CASE", caseDir_.c_str(), 1);
    threadNote_ = capThreadsAtCpuQuota();
    return true;
}

const std::string& ArgList::option(const std::string& name) const
{
    const auto it = values_.find(name);
    if (it == values_.end())
    {
        throw FatalError("Option -" + name + " was not given");
    }
    return it->second;
}

double ArgList::optionScalar(const std::string& name) const
{
    const std::string& v = option(name);
    char* end = nullptr;
    const double d = std::strtod(v.c_str(), &end);
    if (v.empty() || *end != '\0' || !std::isfinite(d))
    {
        throw FatalError("Option -" + name + " expects a number, got '" + v + "'");
    }
    return d;
}

std::vector<TimeDir> ArgList::selectedTimes() const
{
    std::vector<TimeDir> times = listTimes(caseDir_);
    if (found("noZero"))
    {
        std::vector<TimeDir> kept;
        for (const auto& t : times)
        {
            if (t.value != 0)
            {
                kept.push_back(t);
            }
        }
        times = kept;
    }
    if (found("time"))
    {
        try
        {
            times = selectTimes(times, option("time"));
        }
        catch (const std::invalid_argument& e)
        {
            throw FatalError(std::string("Bad -time selection: ") + e.what());
        }
    }
    if (found("latestTime") && !times.empty())
    {
        times = {times.back()};
    }
    return times;
}

void ArgList::printBanner(std::ostream& os) const
{
    const auto now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm tm{};
    localtime_r(&now, &tm);
    char host[256] = "unknown";
    ::gethostname(host, sizeof host - 1);
    os << "/*---------------------------------------------------------------------------*\\\n"
       << "|  sphFoam: multiphase SPH toolkit, OpenFOAM style                            |\n"
       << "|  Version: " << std::left << std::setw(10) << projectVersion() << " Build: "
       << std::setw(49) << buildCommit() << "|\n"
       << "\\*---------------------------------------------------------------------------*/\n"
       << "Exec   : " << commandLine_ << '\n'
       << "Date   : " << std::put_time(&tm, "%b %d %Y") << '\n'
       << "Time   : " << std::put_time(&tm, "%H:%M:%S") << '\n'
       << "Host   : " << host << '\n'
       << "PID    : " << ::getpid() << '\n'
       << "Case   : " << caseDir_ << '\n'
       << "nThreads : " << omp_get_max_threads() << " (OpenMP"
       << (threadNote_.empty() ? "" : ", " + threadNote_) << ")\n"
       << (dryRun() ? "Mode   : dry run (nothing is written)\n" : "")
       << "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n"
       << std::right << std::endl;
}

void ArgList::printHelp(std::ostream& os) const
{
    os << "\nUsage: " << executable_ << " [OPTIONS]\n\n" << synopsis_ << "\n\nOptions:\n";
    for (const auto& name : order_)
    {
        const Option& o = options_.at(name);
        std::string left = "  -" + name + (o.argName.empty() ? "" : " <" + o.argName + ">");
        os << std::left << std::setw(24) << left << ' ' << o.help << '\n';
    }
    os << std::right << "\nVersion " << projectVersion() << ", build " << buildCommit() << "\n";
}

int runApplication(ArgList& args, int argc, char** argv, const std::function<int(ArgList&)>& body)
{
    try
    {
        if (!args.parse(argc, argv))
        {
            return 0;
        }
        return body(args);
    }
    catch (const std::exception& e)
    {
        std::cout.flush();
        printFatal(std::cerr, e);
        return 1;
    }
    catch (...)
    {
        // Not a std::exception (throw 42): still an error, never std::terminate.
        std::cout.flush();
        printFatal(std::cerr, std::runtime_error("Unknown exception (not derived from std::exception)"));
        return 1;
    }
}

} // namespace sph
