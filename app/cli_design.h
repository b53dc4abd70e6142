#pragma once
// `formation-cli sweep` and `formation-cli suggest` (argv as given to main).

int runSweep(int argc, char** argv);
int runSuggest(int argc, char** argv);
