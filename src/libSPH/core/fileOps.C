#include "fileOps.H"
#include "error.H"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <unistd.h>

namespace fs = std::filesystem;

namespace sph
{

static std::string uniqueSuffix()
{
    static thread_local std::mt19937_64 rng(std::random_device{}() ^ static_cast<unsigned>(::getpid()));
    std::ostringstream os;
    os << ::getpid() << '.' << std::hex << (rng() & 0xffffff);
    return os.str();
}

void writeFileAtomic(const std::string& path, const std::string& content)
{
    const fs::path final(path);
    const fs::path tmp = final.parent_path() / ("." + final.filename().string() + ".tmp" + uniqueSuffix());
    {
        std::ofstream os(tmp, std::ios::binary);
        if (!os)
        {
            throw FatalError("Cannot write file \"" + tmp.string() + "\": " + std::strerror(errno));
        }
        os.write(content.data(), static_cast<std::streamsize>(content.size()));
        os.flush();
        if (!os)
        {
            std::error_code ec;
            fs::remove(tmp, ec);
            throw FatalError("Writing \"" + path + "\" failed (disk full?)");
        }
    }
    std::error_code ec;
    fs::rename(tmp, final, ec);
    if (ec)
    {
        fs::remove(tmp, ec);
        throw FatalError("Cannot rename temporary file onto \"" + path + "\": " + ec.message());
    }
}

std::string makeTempDirBeside(const std::string& finalDir)
{
    const fs::path final(finalDir);
    fs::path parent = final.parent_path();
    if (parent.empty())
    {
        parent = ".";
    }
    std::error_code ec;
    fs::create_directories(parent, ec);
    const fs::path tmp = parent / ("." + final.filename().string() + ".tmp" + uniqueSuffix());
    if (!fs::create_directory(tmp, ec))
    {
        throw FatalError("Cannot create temporary directory \"" + tmp.string() + "\": " + ec.message());
    }
    return tmp.string();
}

void commitDirectory(const std::string& tmpDir, const std::string& finalDir)
{
    std::error_code ec;
    if (!fs::exists(finalDir, ec))
    {
        fs::rename(tmpDir, finalDir, ec);
        if (ec)
        {
            throw FatalError("Cannot move \"" + tmpDir + "\" to \"" + finalDir + "\": " + ec.message());
        }
        return;
    }
#ifdef RENAME_EXCHANGE
    if (::renameat2(AT_FDCWD, tmpDir.c_str(), AT_FDCWD, finalDir.c_str(), RENAME_EXCHANGE) == 0)
    {
        fs::remove_all(tmpDir, ec);  // now holds the old contents
        return;
    }
#endif
    // No atomic exchange here: move the old one aside first, then the new in.
    const std::string aside = tmpDir + ".old";
    fs::rename(finalDir, aside, ec);
    if (ec)
    {
        throw FatalError("Cannot replace \"" + finalDir + "\": " + ec.message());
    }
    fs::rename(tmpDir, finalDir, ec);
    if (ec)
    {
        std::error_code ec2;
        fs::rename(aside, finalDir, ec2);
        throw FatalError("Cannot move \"" + tmpDir + "\" to \"" + finalDir + "\": " + ec.message());
    }
    fs::remove_all(aside, ec);
}

bool isDirectory(const std::string& path)
{
    std::error_code ec;
    return fs::is_directory(path, ec);
}

bool isFile(const std::string& path)
{
    std::error_code ec;
    return fs::is_regular_file(path, ec);
}

std::string readFile(const std::string& path)
{
    std::ifstream is(path, std::ios::binary);
    if (!is)
    {
        throw FatalIOError("Cannot open file \"" + path + "\" (missing or unreadable)", path, 0, "");
    }
    std::ostringstream ss;
    ss << is.rdbuf();
    return ss.str();
}

std::string absolutePath(const std::string& path)
{
    std::error_code ec;
    const fs::path p = fs::weakly_canonical(fs::absolute(path), ec);
    return ec ? fs::absolute(path).string() : p.string();
}

} // namespace sph
