// The one parser of formation-cli and the texts generated from the verb table.

#include "cli_verbs.h"

#include "formation/version.h"

#include <algorithm>
#include <iostream>

namespace cli {

Option flag(const char* name, const char* help) { return {name, "", Type::Flag, help}; }
Option text(const char* name, const char* metavar, const char* help) { return {name, metavar, Type::Text, help}; }
Option integer(const char* name, const char* metavar, long long min, long long max, const char* help) {
    return {name, metavar, Type::Integer, help, min, max};
}
Option unsignedInteger(const char* name, const char* metavar, const char* help) {
    return {name, metavar, Type::Unsigned, help};
}
Option real(const char* name, const char* metavar, double lo, double hi, const char* help) {
    return {name, metavar, Type::Real, help, 0, 0, lo, hi};
}
Option realList(const char* name, const char* metavar, const char* help) {
    return {name, metavar, Type::RealList, help};
}
Option shard(const char* name, const char* help) { return {name, "I/K", Type::Shard, help}; }

const Value* Args::last(std::string_view name) const {
    for (auto g = given.rbegin(); g != given.rend(); ++g)
        if (name == g->option->name) return &g->value;
    return nullptr;
}

std::optional<long long> Args::integer(std::string_view name) const {
    const Value* v = last(name);
    return v ? std::optional<long long>(v->integer) : std::nullopt;
}

std::optional<std::string> Args::text(std::string_view name) const {
    const Value* v = last(name);
    return v ? std::optional<std::string>(v->text) : std::nullopt;
}

std::optional<double> Args::real(std::string_view name) const {
    const Value* v = last(name);
    return v ? std::optional<double>(v->real) : std::nullopt;
}

const std::vector<Option>& commonOptions() {
    static const std::vector<Option> options{
        flag("--check", "validate the arguments and the scenario file, print \"ok\" and exit 0 without running"),
        flag("--help", "print this help and exit"),
    };
    return options;
}

const Verb* findVerb(std::string_view name) {
    for (const Verb* v : verbs())
        if (name == v->name) return v;
    return nullptr;
}

namespace {

std::vector<double> parseList(const std::string& flag, const std::string& text) {
    std::vector<double> out;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = text.find(',', start);
        out.push_back(parseNumber<double>(flag, text.substr(start, comma - start), -1e300, 1e300));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return out;
}

Value parseValue(const Option& o, const std::string& flag, const std::string& text) {
    Value v;
    v.text = text;
    switch (o.type) {
    case Type::Flag:
    case Type::Text: break;
    case Type::Integer: v.integer = parseNumber<long long>(flag, text, o.min, o.max); break;
    case Type::Unsigned: v.unsignedInteger = parseNumber<unsigned long long>(flag, text, 0, ~0ULL); break;
    case Type::Real: v.real = parseNumber<double>(flag, text, o.lo, o.hi); break;
    case Type::RealList: v.list = parseList(flag, text); break;
    case Type::Shard: {
        const auto slash = text.find('/');
        if (slash == std::string::npos) throw BadArgument(flag + ": expected I/K, got '" + text + "'");
        v.shardCount = parseNumber<int>(flag + " K", text.substr(slash + 1), 1, 1000000);
        v.shardIndex = parseNumber<int>(flag + " I", text.substr(0, slash), 1, v.shardCount) - 1;
        break;
    }
    }
    return v;
}

const Option* findOption(const Verb& verb, const std::string& name) {
    for (const Option& o : verb.options)
        if (name == o.name) return &o;
    for (const Option& o : commonOptions())
        if (name == o.name) return &o;
    return nullptr;
}

std::string optionLine(const Option& o) {
    std::string head = std::string("  ") + o.name + (*o.metavar ? std::string(" ") + o.metavar : std::string());
    if (head.size() < 26)
        head.resize(26, ' ');
    else
        head += "\n" + std::string(26, ' ');
    return head + o.help + "\n";
}

/// `text` in lines of at most 79 characters, each starting with `indent`.
std::string wrapped(const std::string& text, const std::string& indent) {
    std::string out, line = indent;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find(' ', start);
        if (end == std::string::npos) end = text.size();
        const std::string word = text.substr(start, end - start);
        if (line.size() > indent.size() && line.size() + 1 + word.size() > 79) {
            out += line + "\n";
            line = indent;
        }
        line += (line.size() > indent.size() ? " " : "") + word;
        start = end + 1;
    }
    return out + line + "\n";
}

std::string usageLines(const Verb& v, bool first) {
    std::string out;
    for (const char* line : v.usage) {
        if (line[0] == ' ')  // a continuation of the line before
            out += std::string(21, ' ');
        else
            out += (first ? "usage: formation-cli " : "       formation-cli ");
        out += line;
        out += "\n";
        first = false;
    }
    return out;
}

}  // namespace

Args parse(const Verb& verb, int argc, char** argv, int first) {
    Args a;
    a.verb = verb.name;
    a.command.assign(argv, argv + argc);
    for (int i = first; i < argc; ++i) {
        const std::string arg = argv[i];
        const Option* o = findOption(verb, arg);
        if (o && arg == "--help") {
            a.help = true;
            return a;
        }
        if (o) {
            if (arg == "--check") a.check = true;
            if (arg == "--merge") a.merging = true;
            std::string value;
            if (o->type != Type::Flag) {
                if (i + 1 >= argc) throw BadArgument(arg + " needs a value");
                value = argv[++i];
            }
            a.given.push_back({o, parseValue(*o, arg, value)});
        } else if (!arg.empty() && arg[0] == '-' && arg != "-")
            throw BadArgument("unknown option '" + arg + "'");
        else if (a.merging)
            a.merge.push_back(arg);
        else if (static_cast<int>(a.files.size()) < verb.maxFiles)
            a.files.push_back(arg);
        else
            throw BadArgument("unexpected argument '" + arg + "'");
    }
    return a;
}

std::string verbHelp(const Verb& v) {
    std::string out = usageLines(v, true) + "\n" + wrapped(v.summary, "") + "\nOptions:\n";
    for (const Option& o : v.options) out += optionLine(o);
    for (const Option& o : commonOptions()) out += optionLine(o);
    return out;
}

std::string toolUsage() {
    std::string out;
    bool first = true;
    for (const Verb* v : verbs()) {
        out += usageLines(*v, first);
        first = false;
    }
    return out;
}

std::string toolHelp() {
    std::string out = toolUsage() + "\n" +
                      wrapped("Runs and analyses Formation Designer scenario files (docs/cli.md). Exit status 0 on "
                              "success, 2 with one line on stderr for invalid input or a numerical fault, 1 when an "
                              "output cannot be written.",
                              "") +
                      "\nOptions:\n  --help                  print this help and exit\n"
                      "  --version               print the version and the git commit and exit\n";
    for (const Verb* v : verbs()) {
        out += std::string("\n") + v->name + ":\n" + wrapped(v->summary, "  ");
        for (const Option& o : v->options) out += optionLine(o);
    }
    out += "\nEvery verb also takes:\n";
    for (const Option& o : commonOptions()) out += optionLine(o);
    return out;
}

std::string versionText() {
    return std::string("formation-cli (Formation Designer) ") + std::string(formation::toolVersion()) + "\ncommit " +
           std::string(formation::gitCommit()) + "\n";
}

std::string bashCompletion() {
    std::string verbsWords, cases;
    for (const Verb* v : verbs()) {
        verbsWords += std::string(v->name) + " ";
        std::string all, valued, choices;
        auto add = [&](const Option& o) {
            all += std::string(o.name) + " ";
            if (o.type != Type::Flag) valued += std::string(o.name) + " ";
            if (o.choices) {
                std::string words;
                for (const std::string& w : o.choices()) words += w + " ";
                choices += std::string("            ") + o.name + ") COMPREPLY=($(compgen -W \"" + words +
                           "\" -- \"$cur\")); return ;;\n";
            } else if (o.type == Type::Text)
                choices += std::string("            ") + o.name + ") _formation_cli_files; return ;;\n";
        };
        for (const Option& o : v->options) add(o);
        for (const Option& o : commonOptions()) add(o);
        cases += std::string("    ") + v->name + ")\n        opts=\"" + all + "\"\n        valued=\"" + valued +
                 "\"\n        case $prev in\n" + choices + "        esac ;;\n";
    }
    return "# bash completion for formation-cli, generated from its verb table (formation-cli --bash-completion).\n"
           "_formation_cli_files() {\n"
           "    if declare -F _filedir >/dev/null; then _filedir; else COMPREPLY=($(compgen -f -- \"$cur\")); fi\n"
           "}\n"
           "_formation_cli() {\n"
           "    local cur=${COMP_WORDS[COMP_CWORD]} prev=${COMP_WORDS[COMP_CWORD-1]} opts valued\n"
           "    COMPREPLY=()\n"
           "    if [ \"$COMP_CWORD\" -eq 1 ]; then\n"
           "        COMPREPLY=($(compgen -W \"" +
           verbsWords +
           "--help --version\" -- \"$cur\"))\n"
           "        return\n"
           "    fi\n"
           "    case ${COMP_WORDS[1]} in\n" +
           cases +
           "    *) return ;;\n"
           "    esac\n"
           "    if [[ \" $valued \" == *\" $prev \"* ]]; then return; fi  # a number\n"
           "    if [[ $cur == -* ]]; then\n"
           "        COMPREPLY=($(compgen -W \"$opts\" -- \"$cur\"))\n"
           "    else\n"
           "        _formation_cli_files\n"
           "    fi\n"
           "}\n"
           "complete -o filenames -F _formation_cli formation-cli\n";
}

int checked() {
    std::cout << "ok\n";
    return std::cout ? 0 : 1;
}

}  // namespace cli
