// sphParticles: generates the particles and initial fields of a case from
// system/sphParticlesDict (and the phases of constant/phaseProperties) into
// the 0/ time directory, plus constant/domain for the solver.
// Everything is read and checked before anything is written, and the writes
// are atomic, so bad input never touches existing results.
#include "generation/ParticleGenerator.H"
#include "OpenBoundaries.H"
#include "PhaseProperties.H"
#include "TimeDirectory.H"
#include "argList.H"
#include "fileOps.H"
#include "reportUnusedKeys.H"

#include <iostream>
#include <sstream>

using namespace sph;

static FieldFormat formatFromControlDict(const ArgList& args)
{
    FieldFormat format;
    const std::string path = args.path("system/controlDict");
    if (isFile(path))
    {
        const Dictionary control = Dictionary::read(path);
        try
        {
            format.format = writeFormatFromName(control.getOrDefault<std::string>("writeFormat", "ascii"));
        }
        catch (const std::invalid_argument& e)
        {
            control.fatal("writeFormat", std::string("writeFormat: ") + e.what());
        }
        format.precision = control.getCheckOrDefault<int>(
            "writePrecision", 0, [](const int& v) { return v >= 0 && v <= 17; }, "between 0 and 17");
        std::cout << "Write format from " << path << ": " << writeFormatName(format.format) << "\n";
    }
    return format;
}

int main(int argc, char** argv)
{
    ArgList args("sphParticles", "Generate particles and initial fields into 0/ from system/sphParticlesDict.");
    return runApplication(args, argc, argv, [](ArgList& args) {
        args.printBanner(std::cout);
        const std::string dictPath = args.path("system/sphParticlesDict");
        std::cout << "Reading " << dictPath << '\n';
        const Dictionary dict = Dictionary::read(dictPath);
        std::cout << "Reading " << args.path("constant/phaseProperties") << '\n';
        const PhaseProperties phases = PhaseProperties::read(args.caseDir());
        const FieldFormat format = formatFromControlDict(args);

        // The open boundaries' buffers, when the case has any.
        const std::string openPath = openBoundariesPath(args.caseDir());
        Dictionary openBoundaries;
        if (isFile(openPath))
        {
            std::cout << "Reading " << openPath << '\n';
            openBoundaries = Dictionary::read(openPath);
        }
        ParticleGenerator generator(dict, phases, isFile(openPath) ? &openBoundaries : nullptr);
        const ParticleFields fields = generator.generate();
        std::cout << '\n';
        generator.printSummary(std::cout, fields);
        reportUnusedKeys(std::cout, dict);
        reportUnusedKeys(std::cout, phases.dict());
        if (isFile(openPath))
        {
            reportUnusedKeys(std::cout, openBoundaries);
        }

        if (args.dryRun())
        {
            std::cout << "Dry run: nothing written.\n\nEnd\n";
            return 0;
        }
        std::ostringstream domain;
        domain << "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       dictionary;\n"
                  "    location    \"constant\";\n    object      domain;\n}\n"
                  "// Written by sphParticles from system/sphParticlesDict: do not edit.\n\n";
        generator.domainDict(fields).write(domain);
        writeTimeDirectory(args.caseDir(), "0", fields, TimeState(), format);
        writeFileAtomic(args.path("constant/domain"), domain.str());
        std::cout << "Writing " << fields.size() << " particles to " << args.path("0") << "\n"
                  << "Writing " << args.path("constant/domain") << "\n\nEnd\n";
        return 0;
    });
}
