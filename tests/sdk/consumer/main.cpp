// A program of a user of the C++ SDK: load a scenario, analyse it, print the Theorem 1 bound.
#include <formation/analysis.h>
#include <formation/scenario_io.h>

#include <cstdio>

int main(int argc, char** argv) {
    if (argc != 2) return 2;
    const formation::Report report = formation::analyze(formation::loadScenarioFile(argv[1]).scenario);
    if (!report.theorem1Bound) return std::puts("theorem1_bound null"), 1;
    std::printf("theorem1_bound %.17g\n", *report.theorem1Bound);
}
