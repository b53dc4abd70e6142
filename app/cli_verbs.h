#pragma once
// The formation-cli verb table: each verb is a name, its usage lines, its
// options (name, value, type, range, help) and a run function. One parser
// reads every command line against the verb's options, one error type
// (BadArgument) reports a bad command line, one number parser
// (parseNumber) reads every numeric value. `--help` and `--check` are
// added to every verb by the parser; `--help` text, the man page and the
// bash completion are generated from the table (docs/cli.md).
//
// Adding a verb: a file cli_VERB.cpp defining `const cli::Verb& VERBVerb()`,
// and one line in verbs() (cli_table.cpp).

#include <charconv>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace cli {

/// A bad command line: printed as "error: VERB: message", exit 2.
struct BadArgument : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// `text` as a number of type T in [lo, hi]; BadArgument naming `flag` otherwise
/// ("expected an integer" for integer types, "expected a number" otherwise).
template <class T>
T parseNumber(const std::string& flag, const std::string& text, T lo, T hi) {
    T v{};
    const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
    if (r.ec != std::errc() || r.ptr != text.data() + text.size() || text.empty())
        throw BadArgument(flag +
                          (std::is_integral_v<T> ? ": expected an integer, got '" : ": expected a number, got '") +
                          text + "'");
    if (!(v >= lo && v <= hi)) {
        std::ostringstream range;
        range << lo << ".." << hi;
        throw BadArgument(flag + ": must be in " + range.str() + ", got " + text);
    }
    return v;
}

/// What an option's value is.
enum class Type {
    Flag,  ///< no value
    Text,  ///< a string (a file name, a parameter name)
    Integer,  ///< long long in [min, max]
    Unsigned,  ///< unsigned long long (any)
    Real,  ///< double in [lo, hi]
    RealList,  ///< a,b,c: doubles
    Shard,  ///< I/K with 1 <= I <= K
};

struct Option {
    const char* name;  ///< "--steps"
    const char* metavar;  ///< "N" ("" for a flag)
    Type type;
    const char* help;  ///< one sentence for --help and the man page
    long long min = 0, max = 0;
    double lo = 0, hi = 0;
    /// The values a Text option takes, for the bash completion (nullptr: a file name).
    std::vector<std::string> (*choices)() = nullptr;
};

Option flag(const char* name, const char* help);
Option text(const char* name, const char* metavar, const char* help);
Option integer(const char* name, const char* metavar, long long min, long long max, const char* help);
Option unsignedInteger(const char* name, const char* metavar, const char* help);
Option real(const char* name, const char* metavar, double lo, double hi, const char* help);
Option realList(const char* name, const char* metavar, const char* help);
Option shard(const char* name, const char* help);

/// A parsed option value (the field of its Type is set).
struct Value {
    std::string text;
    long long integer = 0;
    unsigned long long unsignedInteger = 0;
    double real = 0;
    std::vector<double> list;
    int shardIndex = 0, shardCount = 1;  ///< 0-based index
};

struct Given {
    const Option* option;
    Value value;
};

/// A command line read against a verb's options.
struct Args {
    std::string verb;
    std::vector<std::string> files;  ///< positional arguments before --merge
    std::vector<std::string> merge;  ///< positional arguments after --merge
    bool merging = false;
    bool check = false;  ///< --check: validate, do not run
    bool help = false;  ///< --help
    std::vector<Given> given;  ///< the options in command-line order
    std::vector<std::string> command;  ///< argv as given, for provenance

    std::string file() const { return files.empty() ? std::string() : files.front(); }
    bool has(std::string_view name) const { return last(name) != nullptr; }
    /// The value of the last occurrence of `name`, or nullptr.
    const Value* last(std::string_view name) const;
    std::optional<long long> integer(std::string_view name) const;
    std::optional<std::string> text(std::string_view name) const;
    std::optional<double> real(std::string_view name) const;
};

struct Verb {
    const char* name;
    std::vector<const char*> usage;  ///< the lines after "formation-cli "
    const char* summary;  ///< one line: what the verb does
    std::vector<Option> options;  ///< --help and --check are added
    int maxFiles = 1;  ///< positional FILEs (0 or 1)
    bool merge = false;  ///< `--merge` makes the next positionals shard files
    int (*run)(const Args&) = nullptr;
};

/// Every verb, in the order --help lists them (cli_table.cpp).
const std::vector<const Verb*>& verbs();
const Verb* findVerb(std::string_view name);

/// The options every verb has.
const std::vector<Option>& commonOptions();

/// Reads argv[first..argc) against `verb` (BadArgument on a bad command line).
Args parse(const Verb& verb, int argc, char** argv, int first);

/// "usage: formation-cli ..." and the option list of one verb.
std::string verbHelp(const Verb& verb);
/// The whole tool: every usage line, then each verb's options.
std::string toolHelp();
/// The usage lines of every verb (after an unknown command).
std::string toolUsage();
/// "formation-cli (Formation Designer) VERSION" and the commit.
std::string versionText();

/// The bash completion script for formation-cli: the verbs and their options.
std::string bashCompletion();

/// Prints "ok" on stdout (the verb's --check passed); returns 0.
int checked();

}  // namespace cli
