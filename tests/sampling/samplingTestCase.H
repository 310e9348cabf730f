#pragma once
// Shared pieces of the sampling tests: particle lattices, a RunState around
// them, an independent brute-force Shepard sum, temporary directories and
// reading raw set files back.
#include "FunctionObject.H"
#include "ParticleKind.H"
#include "WendlandC2Kernel.H"
#include "error.H"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace sphTest
{

namespace fs = std::filesystem;
using sph::Vector;

inline constexpr int fluid = static_cast<int>(sph::ParticleKind::fluid);
inline constexpr int wall = static_cast<int>(sph::ParticleKind::wall);

// nx by ny particles of spacing dp at ((i + 1/2) dp, (j + 1/2) dp) + origin,
// h = 1.3 dp, m = rho dp^2; the fields are set from the position by init.
inline void addLattice(sph::ParticleFields& f, int nx, int ny, double dp, const Vector& origin, int kind,
                       const std::function<void(const Vector& x, Vector& U, double& rho, double& p, int& phase)>& init)
{
    for (int j = 0; j < ny; ++j)
    {
        for (int i = 0; i < nx; ++i)
        {
            const Vector x = origin + Vector((i + 0.5) * dp, (j + 0.5) * dp, 0);
            Vector U;
            double rho = 1000, p = 0;
            int phase = 0;
            init(x, U, rho, p, phase);
            f.append(x, U, rho, p, rho * dp * dp, 1.3 * dp, phase, kind);
        }
    }
}

inline double wendland2(double r, double h) { return sph::WendlandC2Kernel<2>::W(r, h); }

inline sph::RunState makeState(const sph::ParticleFields& f, const sph::PeriodicBox& box = sph::PeriodicBox(),
                               long index = 0, bool writeTime = true, const std::string& caseDir = ".",
                               const std::string& timeName = "0")
{
    return sph::RunState{f, static_cast<double>(index), index, timeName, writeTime, caseDir, 2, wendland2,
                         sph::WendlandC2Kernel<2>::support, box};
}

// The Shepard average of value(j) at x, by a plain loop over every fluid
// particle and every periodic image within 3 periods: independent of the
// binning and image search under test.
inline double bruteShepard(const sph::ParticleFields& f, const Vector& x, const std::function<double(std::size_t)>& value,
                           const sph::PeriodicBox& box = sph::PeriodicBox(), double* weightSum = nullptr)
{
    double num = 0, den = 0;
    const int kx = box.periodic[0] ? 3 : 0, ky = box.periodic[1] ? 3 : 0;
    const Vector L = box.length();
    for (std::size_t j = 0; j < f.size(); ++j)
    {
        if (f.kind[j] != fluid)
        {
            continue;
        }
        for (int a = -kx; a <= kx; ++a)
        {
            for (int b = -ky; b <= ky; ++b)
            {
                const Vector xj = f.position[j] + Vector(a * L.x, b * L.y, 0);
                const double r = std::hypot(x.x - xj.x, x.y - xj.y);
                const double w = wendland2(r, f.h[j]) * f.mass[j] / f.rho[j];
                num += w * value(j);
                den += w;
            }
        }
    }
    if (weightSum)
    {
        *weightSum = den;
    }
    return num / den;
}

// A fresh directory named after the running test, removed afterwards.
class TempDir
{
public:
    TempDir()
    {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        path_ = fs::temp_directory_path()
              / ("sphSampling_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "_" + info->name());
        fs::remove_all(path_);
        fs::create_directories(path_);
    }
    ~TempDir() { fs::remove_all(path_); }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    const fs::path& path() const { return path_; }
    std::string str() const { return path_.string(); }

private:
    fs::path path_;
};

inline std::string slurp(const fs::path& p)
{
    std::ifstream is(p, std::ios::binary);
    std::ostringstream ss;
    ss << is.rdbuf();
    return ss.str();
}

inline void writeText(const fs::path& p, const std::string& text)
{
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
}

// A raw set file as rows of numbers; every row must have `columns` numbers.
inline std::vector<std::vector<double>> readRaw(const fs::path& p, std::size_t columns)
{
    std::vector<std::vector<double>> rows;
    std::istringstream is(slurp(p));
    std::string line;
    while (std::getline(is, line))
    {
        std::istringstream ls(line);
        std::vector<double> row;
        std::string word;
        while (ls >> word)
        {
            std::size_t used = 0;
            row.push_back(std::stod(word, &used));
            EXPECT_EQ(used, word.size()) << "not a number: " << word << " in " << p;
        }
        EXPECT_EQ(row.size(), columns) << "line '" << line << "' of " << p;
        rows.push_back(row);
    }
    return rows;
}

// Runs f, expecting a FatalIOError at keyword `key` (and at `line` when > 0);
// returns its message.
template<class F>
std::string expectIOError(F&& f, const std::string& key, int line = -1)
{
    try
    {
        f();
    }
    catch (const sph::FatalIOError& e)
    {
        EXPECT_EQ(e.keyword(), key) << e.what();
        if (line > 0)
        {
            EXPECT_EQ(e.line(), line) << e.what();
        }
        return e.message();
    }
    catch (const std::exception& e)
    {
        ADD_FAILURE() << "expected a FatalIOError at " << key << ", got: " << e.what();
        return "";
    }
    ADD_FAILURE() << "expected a FatalIOError at " << key << ", nothing thrown";
    return "";
}

} // namespace sphTest
