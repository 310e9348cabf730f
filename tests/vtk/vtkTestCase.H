#pragma once
// Helpers shared by the tests: a temporary case folder that removes itself,
// particles with distinct values, and whole-file reads.
#include "ParticleFields.H"
#include "ParticleKind.H"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace sph::test
{

namespace fs = std::filesystem;

// <tmp>/sphToVTK_<pid>_<test>/rt: the case folder is called "rt" so that the
// output names are predictable (VTK/rt_<time>.vtp).
class TempCase
{
public:
    TempCase()
    {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        std::string name = std::string(info->test_suite_name()) + "_" + info->name();
        for (char& c : name)
        {
            if (!std::isalnum(static_cast<unsigned char>(c)))
            {
                c = '_';
            }
        }
        root_ = fs::temp_directory_path() / ("sphToVTK_" + std::to_string(::getpid()) + "_" + name);
        fs::remove_all(root_);
        fs::create_directories(root_ / "rt");
    }
    ~TempCase()
    {
        std::error_code ec;
        fs::remove_all(root_, ec);
    }
    TempCase(const TempCase&) = delete;
    TempCase& operator=(const TempCase&) = delete;

    std::string dir() const { return (root_ / "rt").string(); }
    std::string vtkDir() const { return dir() + "/VTK"; }

private:
    fs::path root_;
};

// n particles, every value distinct and not a short decimal (so that a
// rounding writer would be caught), two phases, all five kinds, one extra
// scalar and one extra vector field.
inline ParticleFields makeParticles(std::size_t n, double shift = 0)
{
    ParticleFields f;
    f.phaseNames = {"water", "air"};
    for (std::size_t k = 0; k < n; ++k)
    {
        const double i = static_cast<double>(k);
        f.append({0.1 * i + shift + 1.0 / 3, -0.7 * i + 2.0 / 7, k % 3 ? 1e-3 * i / 9 : 0},
                 {std::sin(i + shift), std::cos(i), 1 / (i + 3)}, 1000 + i / 7, 101325 * std::exp(-i / 11),
                 1e-3 * (1 + i / 13), 0.01 + i * 1e-5 / 3, static_cast<int>(k % 2), static_cast<int>(k % nParticleKinds));
    }
    f.extraScalars["alpha"].resize(n);
    f.extraVectors["force"].resize(n);
    for (std::size_t k = 0; k < n; ++k)
    {
        f.extraScalars["alpha"][k] = std::sqrt(static_cast<double>(k) + 0.5) + shift;
        f.extraVectors["force"][k] = {-1.0 * k / 17, 2.0 / (k + 1), std::log(k + 2.0)};
    }
    return f;
}

inline std::string fileText(const std::string& path)
{
    std::ifstream is(path, std::ios::binary);
    std::ostringstream ss;
    ss << is.rdbuf();
    return ss.str();
}

} // namespace sph::test
