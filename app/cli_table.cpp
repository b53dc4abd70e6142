// The verb table of formation-cli: one line per verb, in the order --help lists them.

#include "cli_verbs.h"

const cli::Verb& simulateVerb();
const cli::Verb& analyzeVerb();
const cli::Verb& generateVerb();
const cli::Verb& estimateVerb();
const cli::Verb& sweepVerb();
const cli::Verb& suggestVerb();
const cli::Verb& commandsVerb();

namespace cli {

const std::vector<const Verb*>& verbs() {
    static const std::vector<const Verb*> table{
        &simulateVerb(), &analyzeVerb(), &generateVerb(), &estimateVerb(),
        &sweepVerb(),    &suggestVerb(), &commandsVerb(),
    };
    return table;
}

}  // namespace cli
