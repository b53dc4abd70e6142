#include "formation/commands.h"

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <unordered_map>

namespace formation {

namespace {

/// Shortest round-trip text of v (as CsvWriter writes it).
void appendNumber(std::string& out, double v) {
    char buf[32];
    out.append(buf, static_cast<std::size_t>(std::to_chars(buf, buf + sizeof buf, v).ptr - buf));
}

void appendInt(std::string& out, long long v) {
    char buf[24];
    out.append(buf, static_cast<std::size_t>(std::to_chars(buf, buf + sizeof buf, v).ptr - buf));
}

/// Decimals that show the multiples of s: the fewest d in 2..9 with s a multiple of 10^-d (to 1e-9 relative).
int decimalsFor(double s) {
    for (int d = 2; d < 9; ++d) {
        const double scaled = s * std::pow(10.0, d);
        if (std::fabs(scaled - std::round(scaled)) <= 1e-9 * scaled) return d;
    }
    return 9;
}

std::string fixed(double v, int decimals) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

/// u2 in degrees: j * 180 / m when u2 is exactly j pi/m (the values (8) produces), else u2 * 180 / pi.
std::string degrees(double u2, int m) {
    const double unit = kPi / m;
    const double j = std::round(u2 / unit);
    const double deg = j * unit == u2 ? j * 180.0 / m : u2 * 180.0 / kPi;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%+.8g\u00b0", deg);
    return buf;
}

struct Key {
    std::uint64_t u1, u2;
    int u3;
    bool operator==(const Key&) const = default;
};
struct KeyHash {
    std::size_t operator()(const Key& k) const {
        return static_cast<std::size_t>((k.u1 * 0x9E3779B97F4A7C15ull) ^ (k.u2 * 0xC2B2AE3D27D4EB4Full) ^
                                        static_cast<std::uint64_t>(k.u3));
    }
};

std::uint64_t bitsOf(double v) {
    std::uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    return b;
}

constexpr std::size_t kFlushBytes = 1u << 20;

}  // namespace

std::string commandReading(const Input& u, double step, int rotationDivisions) {
    std::string out;
    if (u.u2 != 0.0) out = "rotate " + degrees(u.u2, rotationDivisions);
    if (u.u1 != 0.0) {
        if (!out.empty()) out += ", ";
        out += (u.u3 == 0 ? "walk straight " : "walk lateral ") + fixed(u.u1, decimalsFor(step)) + " m";
        if (u.u3 == 0 && u.u1 < 0.0) out += " (backwards)";
        if (u.u3 != 0) out += u.u1 > 0.0 ? " (to the right)" : " (to the left)";
    }
    return out.empty() ? "stand" : out;
}

struct CommandsWriter::Impl {
    std::ostream* csv = nullptr;
    std::ostream* json = nullptr;
    std::string name;
    double step = 0.0;
    int m = kPaperRotationDivisions;
    std::string csvBuf, jsonBuf;
    bool firstCommand = true;
    /// Per distinct input: the end of its CSV row and of its JSON object.
    std::unordered_map<Key, std::pair<std::string, std::string>, KeyHash> cache;

    const std::pair<std::string, std::string>& tail(double u1, double u2, int u3) {
        const Key key{bitsOf(u1), bitsOf(u2), u3};
        auto it = cache.find(key);
        if (it != cache.end()) return it->second;
        const std::string reading = commandReading({u1, u2, u3}, step, m);
        std::string c, j;
        appendNumber(c, u1);
        c += ',';
        appendNumber(c, u2);
        c += ',';
        appendInt(c, u3);
        c += ",\"" + reading + "\"\n";  // a reading holds no double quote
        j = "\"u1\": ";
        appendNumber(j, u1);
        j += ", \"u2\": ";
        appendNumber(j, u2);
        j += ", \"u3\": ";
        appendInt(j, u3);
        j += ", \"reading\": \"" + reading + "\"}";
        return cache.emplace(key, std::make_pair(std::move(c), std::move(j))).first->second;
    }

    void flush(bool force) {
        if (csv && (force || csvBuf.size() >= kFlushBytes)) {
            csv->write(csvBuf.data(), static_cast<std::streamsize>(csvBuf.size()));
            csvBuf.clear();
        }
        if (json && (force || jsonBuf.size() >= kFlushBytes)) {
            json->write(jsonBuf.data(), static_cast<std::streamsize>(jsonBuf.size()));
            jsonBuf.clear();
        }
    }

    void header(const Frame& f) {
        const LoopState& s = *f.state;
        if (csv) csvBuf += "t,robot,u1,u2,u3,reading\n";
        if (!json) return;
        jsonBuf += "{\n  \"format\": \"formation-commands\",\n  \"version\": 1,\n  \"name\": ";
        jsonBuf += nlohmann::json(name).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
        jsonBuf += ",\n  \"robots\": ";
        appendInt(jsonBuf, s.size());
        jsonBuf += ",\n  \"steps\": ";
        appendInt(jsonBuf, f.steps);
        jsonBuf += ",\n  \"step\": ";
        appendNumber(jsonBuf, step);
        jsonBuf += ",\n  \"rotation_divisions\": ";
        appendInt(jsonBuf, m);
        jsonBuf += ",\n  \"start\": [";
        for (int i = 0; i < s.size(); ++i) {
            jsonBuf += i ? ",\n    {\"robot\": " : "\n    {\"robot\": ";
            appendInt(jsonBuf, i + 1);
            jsonBuf += ", \"x\": ";
            appendNumber(jsonBuf, s.x[i]);
            jsonBuf += ", \"y\": ";
            appendNumber(jsonBuf, s.y[i]);
            jsonBuf += ", \"theta\": ";
            appendNumber(jsonBuf, s.theta[i]);
            jsonBuf += '}';
        }
        jsonBuf += "\n  ],\n  \"commands\": [";
    }
};

CommandsWriter::CommandsWriter(const Scenario& scenario, std::ostream* csv, std::ostream* json)
    : impl_(std::make_unique<Impl>()) {
    impl_->csv = csv;
    impl_->json = json;
    impl_->name = scenario.name;
    impl_->step = scenario.controller.step;
    impl_->m = scenario.controller.rotationDivisions;
}

CommandsWriter::~CommandsWriter() = default;

void CommandsWriter::onFrame(const Frame& f) {
    Impl& im = *impl_;
    if (f.t == 0) {
        im.firstCommand = true;
        im.header(f);
    }
    if (f.inputs) {
        const StepInputs& in = *f.inputs;
        const int n = f.state->size();
        std::string prefix;
        appendInt(prefix, f.t);
        prefix += ',';
        for (int i = 0; i < n; ++i) {
            const auto& [c, j] = im.tail(in.u1[i], in.u2[i], in.u3[i]);
            if (im.csv) {
                im.csvBuf += prefix;
                appendInt(im.csvBuf, i + 1);
                im.csvBuf += ',';
                im.csvBuf += c;
            }
            if (im.json) {
                im.jsonBuf += im.firstCommand ? "\n    {\"t\": " : ",\n    {\"t\": ";
                im.firstCommand = false;
                appendInt(im.jsonBuf, f.t);
                im.jsonBuf += ", \"robot\": ";
                appendInt(im.jsonBuf, i + 1);
                im.jsonBuf += ", ";
                im.jsonBuf += j;
            }
        }
    }
    const bool last = f.t == f.steps;
    if (last && im.json) im.jsonBuf += "\n  ]\n}\n";
    im.flush(last);
    if (last) {
        if (im.csv) im.csv->flush();
        if (im.json) im.json->flush();
    }
}

void writeCommands(const Scenario& scenario, int steps, std::ostream* csv, std::ostream* json) {
    CommandsWriter writer(scenario, csv, json);
    SimulationOptions options;
    options.steps = steps;
    options.twin = false;
    simulate(scenario, options, {&writer});
}

}  // namespace formation
