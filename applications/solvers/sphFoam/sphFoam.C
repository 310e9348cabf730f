// sphFoam: weakly-compressible multiphase SPH solver (Alvarado-Rodriguez et al.).
// The time loop; reading the case, the step and the writing are library
// functions (src/libSPH/solver/SolverCase.H).
#include "SolverCase.H"
#include "argList.H"

#include <iostream>

using namespace sph;

int main(int argc, char** argv)
{
    ArgList args("sphFoam", "Solve the case: weakly-compressible SPH, one or more fluid phases.");
    args.addOption("time", "T", "Start from the time directory of time T (overrides controlDict's startFrom and startTime)");
    args.addBoolOption("latestTime", "Start from the latest time directory (overrides controlDict's startFrom)");
    args.addOption("device", "cpu|cuda|auto", "Where the particles are stepped (overrides controlDict's device; default auto: the GPU when one is present)");
    return runApplication(args, argc, argv, [](ArgList& args) {
        args.printBanner(std::cout);
        SolverCase run(args, std::cout);
        run.printSummary(std::cout);
        if (args.dryRun())
        {
            std::cout << "Dry run: nothing written.\n\nEnd\n";
            return 0;
        }
        std::cout << "Starting time loop\n\n";
        run.start();
        while (run.running())
        {
            run.advance();
        }
        run.finish();
        return 0;
    });
}
