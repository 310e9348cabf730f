#pragma once
// Helpers for tests that run the applications as a user does: run a shell
// command and collect its output, read a file, take a snapshot of a case.
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace sphTestCommon
{

struct RunResult
{
    int status;          // exit status, -1 when it did not exit normally
    std::string output;  // stdout and stderr
};

inline RunResult run(const std::string& command)
{
    FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
    std::string out;
    std::array<char, 4096> buf;
    while (pipe && std::fgets(buf.data(), buf.size(), pipe))
    {
        out += buf.data();
    }
    const int st = pipe ? ::pclose(pipe) : -1;
    return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, out};
}

inline std::string slurp(const std::filesystem::path& p)
{
    std::ifstream is(p, std::ios::binary);
    std::ostringstream ss;
    ss << is.rdbuf();
    return ss.str();
}

// Every file under dir with its contents (log.* files left out when asked),
// to show that a failed run changed nothing.
inline std::map<std::string, std::string> snapshot(const std::filesystem::path& dir, bool withLogs = true)
{
    std::map<std::string, std::string> files;
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    {
        if (e.is_regular_file() && (withLogs || e.path().filename().string().rfind("log.", 0) != 0))
        {
            files[std::filesystem::relative(e.path(), dir).string()] = slurp(e.path());
        }
    }
    return files;
}

} // namespace sphTestCommon
