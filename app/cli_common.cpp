#include "cli_common.h"

#include "formation/error.h"
#include "formation/scenario.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <unistd.h>

namespace cli {

std::string oneLine(const std::string& s) { return formation::escapeControlCharacters(s, "\\x"); }

void parseShard(const std::string& v, int& index, int& count) {
    const auto slash = v.find('/');
    if (slash == std::string::npos) throw BadArgument("--shard: expected I/K, got '" + v + "'");
    count = parseNumber<int>("--shard K", v.substr(slash + 1), 1, 1000000);
    index = parseNumber<int>("--shard I", v.substr(0, slash), 1, count) - 1;
}

std::string readFile(const std::string& name) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(name, ec)) throw formation::InputError(name, "not a readable regular file");
    if (std::filesystem::file_size(name, ec) > static_cast<std::uintmax_t>(formation::Limits::kMaxFileBytes))
        throw formation::InputError(name, "larger than the file size limit");
    std::ifstream in(name, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    if (!in && !in.eof()) throw formation::InputError(name, "cannot be read");
    return s.str();
}

bool writeAtomically(const std::string& name, const std::string& text) {
    const std::string tmp = name + ".tmp" + std::to_string(::getpid());
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) return false;
        out << text;
        out.close();
        if (!out) {
            std::remove(tmp.c_str());
            return false;
        }
    }
    std::error_code ec;
    std::filesystem::rename(tmp, name, ec);
    if (ec) std::remove(tmp.c_str());
    return !ec;
}

}  // namespace cli
