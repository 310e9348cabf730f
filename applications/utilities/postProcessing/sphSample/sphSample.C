// sphSample: samples the particle fields of written time directories along
// lines, as OpenFOAM's "postProcess -func sample" does for a mesh. Reads the
// same keywords as the "sets" function object (fields, sets, setFormat,
// interpolationScheme) from system/sampleDict (or -dict FILE), the kernel
// from system/sphSchemes and the dimensions and periodic directions from
// constant/domain, and writes postProcessing/<dict name>/<time>/.
// Every time is read and sampled before anything is written, so an error
// at any time leaves postProcessing/ as it was.
#include "CubicSplineKernel.H"
#include "LineSampler.H"
#include "SolverSettings.H"
#include "TimeDirectory.H"
#include "WendlandC2Kernel.H"
#include "WendlandC4Kernel.H"
#include "argList.H"
#include "error.H"
#include "fileOps.H"
#include "reportUnusedKeys.H"

#include <filesystem>
#include <iostream>

using namespace sph;

namespace
{

struct CaseGeometry
{
    int dimensions = 2;
    PeriodicBox periodic;
};

CaseGeometry readDomain(const ArgList& args)
{
    const std::string path = args.path("constant/domain");
    if (!isFile(path))
    {
        throw FatalError("Cannot find " + path + ": generate the particles with sphParticles first");
    }
    std::cout << "Reading " << path << '\n';
    const Dictionary domain = Dictionary::read(path);
    CaseGeometry g;
    g.dimensions = domain.getCheck<int>("dimensions", [](const int& d) { return d == 2 || d == 3; }, "2 or 3");
    const auto periodic = domain.getOrDefault<std::vector<std::string>>("periodic", {});
    for (const auto& axis : periodic)
    {
        const int a = axis == "x" ? 0 : (axis == "y" ? 1 : (axis == "z" ? 2 : -1));
        if (a < 0 || a >= g.dimensions)
        {
            domain.fatal("periodic", "Unknown periodic direction '" + axis + "' for a " + std::to_string(g.dimensions)
                                         + "-D case (valid: x y" + (g.dimensions == 3 ? " z)" : ")"));
        }
        g.periodic.periodic[static_cast<std::size_t>(a)] = true;
    }
    if (!periodic.empty())
    {
        // The period is the domain box.
        g.periodic.min = domain.get<Vector>("min");
        g.periodic.max = domain.get<Vector>("max");
        for (int a = 0; a < g.dimensions; ++a)
        {
            if (g.periodic.periodic[static_cast<std::size_t>(a)] && !(g.periodic.max[a] > g.periodic.min[a]))
            {
                domain.fatal("max", "The periodic direction " + std::string(1, "xyz"[a])
                                        + " needs max > min in constant/domain");
            }
        }
    }
    return g;
}

// The run's kernel, from system/sphSchemes as the solver reads it.
std::function<double(double, double)> readKernel(const ArgList& args, int dims, std::string& name, bool& noSlipWalls)
{
    const std::string path = args.path("system/sphSchemes");
    name = "wendlandC2";
    noSlipWalls = false;
    if (isFile(path))
    {
        std::cout << "Reading " << path << '\n';
        const Dictionary schemes = Dictionary::read(path);
        name = schemes.getChoiceOrDefault("kernel", kernelNames(), "wendlandC2");
        // The wall model decides what the velocity is next to a wall (RunState::noSlipWalls).
        if (const Dictionary* b = schemes.findDict("boundary"))
        {
            noSlipWalls = b->getChoiceOrDefault("type", {"dynamic", "noSlip"}, "dynamic") == "noSlip";
        }
    }
    else
    {
        std::cout << "No " << path << ": kernel wendlandC2 (the solver's default)\n";
    }
    if (name == "cubicSpline")
    {
        if (dims == 2) return [](double r, double h) { return CubicSplineKernel<2>::W(r, h); };
        return [](double r, double h) { return CubicSplineKernel<3>::W(r, h); };
    }
    if (name == "wendlandC4")
    {
        if (dims == 2) return [](double r, double h) { return WendlandC4Kernel<2>::W(r, h); };
        return [](double r, double h) { return WendlandC4Kernel<3>::W(r, h); };
    }
    if (dims == 2) return [](double r, double h) { return WendlandC2Kernel<2>::W(r, h); };
    return [](double r, double h) { return WendlandC2Kernel<3>::W(r, h); };
}

} // namespace

int main(int argc, char** argv)
{
    ArgList args("sphSample",
                 "Sample particle fields along lines (OpenFOAM sets) of system/sampleDict\n"
                 "into postProcessing/<dictionary name>/<time>/ in the raw set format.");
    args.addTimeOptions();
    args.addOption("dict", "file", "Sampling dictionary, relative to the case (default: system/sampleDict)");
    return runApplication(args, argc, argv, [](ArgList& args) {
        args.printBanner(std::cout);
        std::string dictPath = args.found("dict") ? args.option("dict") : "system/sampleDict";
        if (dictPath.empty() || dictPath[0] != '/')
        {
            dictPath = args.path(dictPath);
        }
        std::cout << "Reading " << dictPath << '\n';
        const Dictionary dict = Dictionary::read(dictPath);
        // The keywords of OpenFOAM's sampleDict that mean nothing here.
        if (dict.found("type"))
        {
            dict.getChoice("type", {"sets"});
        }
        if (dict.found("libs"))
        {
            dict.lookupEntry("libs");
        }
        LineSampler sampler(dict);
        const CaseGeometry geometry = readDomain(args);
        std::string kernelName;
        bool noSlipWalls = false;
        const auto W = readKernel(args, geometry.dimensions, kernelName, noSlipWalls);
        constexpr double support = WendlandC2Kernel<2>::support;
        static_assert(CubicSplineKernel<2>::support == support && WendlandC4Kernel<2>::support == support,
                      "every kernel reaches 2 h");
        reportUnusedKeys(std::cout, dict);

        const std::string outName = std::filesystem::path(dictPath).filename().string();
        const std::string outRoot = args.path("postProcessing/" + outName);
        std::cout << "Kernel " << kernelName << ", " << geometry.dimensions << "-D\nFields (";
        for (std::size_t i = 0; i < sampler.fieldNames().size(); ++i)
        {
            std::cout << (i ? " " : "") << sampler.fieldNames()[i];
        }
        std::cout << ")\nSets:\n";
        for (const auto& s : sampler.sets())
        {
            std::cout << "    " << s.name() << ": uniform, " << s.points().size() << " points, axis "
                      << SampleSet::axisNames()[static_cast<std::size_t>(s.axis())] << '\n';
        }

        const std::vector<TimeDir> times = args.selectedTimes();
        if (times.empty())
        {
            throw FatalError("No time directory to sample in " + args.caseDir()
                             + (args.found("time") || args.found("noZero") ? " (with this time selection)" : ""));
        }

        // Everything is sampled first: the results are small, and an error at
        // the last time must not leave the earlier ones half replaced.
        std::vector<std::pair<TimeDir, std::vector<LineSampler::Result>>> sampled;
        for (const TimeDir& t : times)
        {
            std::cout << "\nTime = " << t.name << '\n';
            TimeState ts;
            const ParticleFields fields = readTimeDirectory(args.caseDir(), t.name, &ts);
            RunState state{fields,   ts.value,           ts.index, t.name, true, args.caseDir(),
                           geometry.dimensions, W, support, geometry.periodic};
            state.noSlipWalls = noSlipWalls;
            auto results = sampler.sample(state);
            for (const auto& r : results)
            {
                const SampleSet& s = sampler.sets()[r.set];
                std::cout << "    " << s.name() << ": " << r.points.size() << " of " << s.points().size()
                          << " points in the fluid\n";
            }
            sampled.emplace_back(t, std::move(results));
        }

        if (args.dryRun())
        {
            std::cout << "\nDry run: nothing written.\n\nEnd\n";
            return 0;
        }
        std::cout << '\n';
        for (const auto& [t, results] : sampled)
        {
            for (const auto& path : sampler.write(results, outRoot + "/" + t.name))
            {
                std::cout << "Writing " << path << '\n';
            }
        }
        std::cout << "\nEnd\n";
        return 0;
    });
}
