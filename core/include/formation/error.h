#pragma once
// The one exception type of the core for bad input. It carries where the
// problem is (a JSON path such as "robots[3].theta", or an expression name)
// and what is wrong; what() is "path: message".

#include <sstream>
#include <stdexcept>
#include <string>

namespace formation {

/// `text` for a one-line message: each control character (NUL too) becomes
/// `prefix` followed by two hex digits (`\x` for expressions, `\u00` as in
/// JSON for keys).
inline std::string escapeControlCharacters(const std::string& text, const char* prefix) {
    static const char* hex = "0123456789abcdef";
    std::string out;
    for (const char ch : text) {
        const auto c = static_cast<unsigned char>(ch);
        if (c >= 0x20 && c != 0x7f) {
            out += ch;
            continue;
        }
        out += prefix;
        out += hex[c >> 4];
        out += hex[c & 15];
    }
    return out;
}

/// A value as messages print it: 6 significant digits (e.g. "-0.5", "1e+200").
inline std::string formatValue(double v) {
    std::ostringstream s;
    s.precision(6);
    s << v;
    return s.str();
}

class InputError : public std::runtime_error {
public:
    InputError(std::string path, std::string message)
        : std::runtime_error(path.empty() ? message : path + ": " + message), path_(std::move(path)),
          message_(std::move(message)) {}

    const std::string& path() const { return path_; }
    const std::string& message() const { return message_; }

private:
    std::string path_;
    std::string message_;
};

/// A numerical fault found while running (a state that became non-finite).
class NumericalError : public std::runtime_error {
public:
    NumericalError(int t, std::string message) : std::runtime_error(message), t_(t) {}
    int time() const { return t_; }

private:
    int t_;
};

/// Thrown by long computations whose cancel flag was raised.
class Cancelled : public std::runtime_error {
public:
    Cancelled() : std::runtime_error("cancelled") {}
};

}  // namespace formation
