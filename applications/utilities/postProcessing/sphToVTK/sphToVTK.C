// sphToVTK: converts the particle fields of each selected time directory to
// VTK XML PolyData in <case>/VTK (like OpenFOAM's foamToVTK), with a ParaView
// .vtp.series file so that ParaView opens all times as one time series.
#include "TimeDirectory.H"
#include "VTKParticleWriter.H"
#include "argList.H"
#include "error.H"

#include <filesystem>
#include <iostream>

using namespace sph;

static int convert(ArgList& args)
{
    args.printBanner(std::cout);
    const std::vector<TimeDir> times = args.selectedTimes();
    if (times.empty())
    {
        const std::vector<TimeDir> all = listTimes(args.caseDir());
        throw FatalError(all.empty() ? "No time directories in case \"" + args.caseDir() + "\": nothing to convert"
                                     : "The time options select none of the time directories (" + timeNameList(all)
                                           + "): nothing to convert");
    }
    std::vector<std::string> fields;
    if (args.found("fields"))
    {
        fields = parseWordList(args.option("fields"));
        if (fields.empty())
        {
            throw FatalError("-fields '" + args.option("fields") + "' lists no field");
        }
    }
    // The case folder's own name (not "." when run inside it) prefixes every file.
    const std::string caseName = std::filesystem::path(args.caseDir()).filename().string();
    const VTKParticleWriter writer(args.path("VTK"), caseName, args.found("ascii"), fields);
    std::cout << "Format : " << (args.found("ascii") ? "ascii" : "binary, zlib-compressed") << "\n\n";

    std::vector<VTKSeriesEntry> converted;
    for (const auto& t : times)
    {
        TimeState state;
        const ParticleFields f = readTimeDirectory(args.caseDir(), t.name, &state);
        const std::string file = writer.fileName(t.name);
        if (args.dryRun())
        {
            writer.arrayNames(f, t.name);  // checks -fields as a real run would
        }
        else
        {
            writer.write(f, state.value, t.name);
            // After every time, so that the series always lists what is there.
            writer.writeSeries({{file, state.value}});
        }
        converted.push_back({file, state.value});
        std::cout << "Time = " << t.name << "  particles: " << f.size() << "  -> VTK/" << file
                  << (args.dryRun() ? "  (dry run: not written)" : "") << std::endl;
    }
    const std::size_t nSeries = writer.seriesEntries(converted).size();
    std::cout << '\n' << (args.dryRun() ? "Would write" : "Wrote") << " VTK/" << writer.seriesFileName() << " ("
              << nSeries << (nSeries == 1 ? " time" : " times") << ")\n\nEnd\n";
    return 0;
}

int main(int argc, char** argv)
{
    ArgList args("sphToVTK",
                 "Writes the particles of each selected time as VTK XML PolyData, VTK/<case>_<time>.vtp,\n"
                 "and VTK/<case>.vtp.series listing every time for ParaView.");
    args.addTimeOptions();
    args.addOption("fields", "list", "Point fields to write, e.g. '(U p)' (default: all)");
    args.addBoolOption("ascii", "Write uncompressed ascii VTK (for debugging; default compressed binary)");
    return runApplication(args, argc, argv, convert);
}
