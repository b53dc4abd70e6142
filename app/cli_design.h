#pragma once
// `formation-cli sweep`, `suggest` and `commands` (argv as given to main).

int runSweep(int argc, char** argv);
int runSuggest(int argc, char** argv);
int runCommands(int argc, char** argv);
