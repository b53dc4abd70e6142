#pragma once
// `formation-cli estimate` (argv as given to main; argv[1] is "estimate").

int runEstimate(int argc, char** argv);
