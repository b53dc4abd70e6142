#include "cli_common.h"

#include "formation/atomic_file.h"
#include "formation/error.h"
#include "formation/printable.h"
#include "formation/scenario.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace cli {

std::string oneLine(const std::string& s) { return formation::printableLine(s); }

formation::LoadedScenario loadWithWarnings(const std::string& file) {
    formation::LoadedScenario loaded = formation::loadScenarioFile(file);
    for (const std::string& w : loaded.warnings) std::cerr << "warning: " << oneLine(w) << "\n";
    return loaded;
}

int guarded(const std::string& where, const std::function<int()>& body, bool named) {
    std::string what;
    try {
        return body();
    } catch (const formation::InputError& e) {
        what = e.what();
        named = named || what.rfind(where, 0) == 0 || what.rfind("--", 0) == 0;
    } catch (const formation::NumericalError& e) {
        what = e.what();
    }
    std::cerr << "error: " << oneLine(named ? what : where + ": " + what) << "\n";
    return 2;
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
    return formation::writeFileAtomically(name, text).empty();
}

}  // namespace cli
