#include "formation/scenario_io.h"

#include "formation/error.h"
#include "formation/robot_model.h"
#include "formation/rules.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace formation {

using nlohmann::json;

namespace {

std::string typeName(const json& v) {
    if (v.is_number_integer() || v.is_number_unsigned()) return "an integer";
    if (v.is_number()) return "a number";
    return std::string("a") + (v.is_object() || v.is_array() ? "n " : " ") + v.type_name();
}

/// A key as it appears in a path or message: control characters (NUL too)
/// escaped as in JSON, so that what() stays one complete line.
std::string displayKey(const std::string& key) { return escapeControlCharacters(key, "\\u00"); }

/// Reads one object, remembering which keys were consumed so that the rest
/// can be reported as unknown.
class Reader {
public:
    Reader(const json& obj, std::string path, std::vector<std::string>& warnings)
        : obj_(obj), path_(std::move(path)), warnings_(warnings) {
        if (!obj_.is_object())
            throw InputError(path_.empty() ? std::string() : path_, "expected an object, got " + typeName(obj_));
    }
    ~Reader() = default;

    std::string at(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

    bool has(const std::string& key) const { return obj_.contains(key); }

    const json& get(const std::string& key) {
        used_.insert(key);
        auto it = obj_.find(key);
        if (it == obj_.end()) throw InputError(at(key), "missing key");
        return *it;
    }

    double number(const std::string& key) { return asNumber(get(key), at(key)); }
    std::string string(const std::string& key) {
        const json& v = get(key);
        if (!v.is_string()) throw InputError(at(key), "expected a string, got " + typeName(v));
        return v.get<std::string>();
    }
    bool boolean(const std::string& key) {
        const json& v = get(key);
        if (!v.is_boolean()) throw InputError(at(key), "expected true or false, got " + typeName(v));
        return v.get<bool>();
    }
    long long integer(const std::string& key) { return asInteger(get(key), at(key)); }

    void warnUnknown() const {
        for (auto it = obj_.begin(); it != obj_.end(); ++it)
            if (!used_.count(it.key())) warnings_.push_back(at(displayKey(it.key())) + ": unknown key (ignored)");
    }

    static double asNumber(const json& v, const std::string& path) {
        if (!v.is_number()) throw InputError(path, "expected a number, got " + typeName(v));
        const double d = v.get<double>();
        if (!std::isfinite(d)) throw InputError(path, "must be a finite number");
        return d;
    }
    static long long asInteger(const json& v, const std::string& path) {
        // is_number_integer() is also true for unsigned values: test those first.
        if (v.is_number_unsigned()) {
            const auto u = v.get<unsigned long long>();
            if (u > static_cast<unsigned long long>(1LL << 62)) throw InputError(path, "integer is too large");
            return static_cast<long long>(u);
        }
        if (v.is_number_integer()) return v.get<long long>();
        if (v.is_number_float()) {
            const double d = v.get<double>();
            if (std::isfinite(d) && d == std::floor(d) && std::fabs(d) < 4e18) return static_cast<long long>(d);
            throw InputError(path, "expected an integer, got " + v.dump());
        }
        throw InputError(path, "expected an integer, got " + typeName(v));
    }

private:
    const json& obj_;
    std::string path_;
    std::vector<std::string>& warnings_;
    std::set<std::string> used_;
};

const json& requireArray(const json& v, const std::string& path) {
    if (!v.is_array()) throw InputError(path, "expected an array, got " + typeName(v));
    return v;
}

/// Throws the message of a rule that does not hold.
void require(const std::string& path, const std::string& message) {
    if (!message.empty()) throw InputError(path, message);
}

std::string item(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

Vec2 pair(const json& v, const std::string& path) {
    requireArray(v, path);
    if (v.size() != 2)
        throw InputError(path, "expected [x, y] (2 numbers), got " + std::to_string(v.size()) + " values");
    return {Reader::asNumber(v[0], item(path, 0)), Reader::asNumber(v[1], item(path, 1))};
}

/// "\"proposed\" or \"existing\"": the registered laws' keys.
std::string lawKeys() {
    std::string out;
    const auto laws = allLaws();
    for (std::size_t i = 0; i < laws.size(); ++i)
        out += std::string(i == 0 ? "" : i + 1 == laws.size() ? " or " : ", ") + "\"" + laws[i]->key() + "\"";
    return out;
}

bool inObject(const ParameterSpec& p, std::string_view object) { return std::string_view(p.path).starts_with(object); }

/// The numeric parameters of one file object (formation/laws.h), in file order.
void readParameters(Reader& r, std::string_view object, Scenario& sc) {
    for (const ParameterSpec* p : allParameters())
        if (inObject(*p, object)) p->set(sc, r.number(p->key));
}

/// The same, written.
void writeParameters(nlohmann::ordered_json& j, std::string_view object, const Scenario& sc) {
    for (const ParameterSpec* p : allParameters())
        if (inObject(*p, object)) j[p->key] = p->get(sc);
}

Scenario readScenario(const json& root, std::vector<std::string>& warnings) {
    if (!root.is_object())
        throw InputError("", "not a scenario: the top level is " + typeName(root) + ", expected an object");
    Reader top(root, "", warnings);
    if (!top.has("format"))
        throw InputError("format", std::string("missing key: not a scenario file (expected \"") + kFormatTag + "\")");
    const std::string format = top.string("format");
    if (format != kFormatTag)
        throw InputError("format",
                         "not a scenario file: \"" + displayKey(format) + "\" (expected \"" + kFormatTag + "\")");
    const long long version = top.integer("version");
    if (version > kFormatVersion)
        throw InputError("version", "version " + std::to_string(version) + " is newer than this program reads (" +
                                        std::to_string(kFormatVersion) + "); update Formation Designer");
    if (version < 1) throw InputError("version", "must be 1 or 2, got " + std::to_string(version));

    Scenario sc;
    if (top.has("name"))
        sc.name = top.string("name");
    else
        top.get("name");  // "missing key"

    const json& robots = requireArray(top.get("robots"), "robots");
    // The rules of validate() (formation/rules.h), applied while reading.
    require("robots", rules::robotCount(robots.size()));
    sc.robots.reserve(robots.size());
    for (std::size_t i = 0; i < robots.size(); ++i) {
        Reader r(robots[i], item("robots", i), warnings);
        RobotPose p;
        p.x = r.number("x");
        p.y = r.number("y");
        p.theta = r.number("theta");
        r.warnUnknown();
        sc.robots.push_back(p);
    }

    const json& formation = requireArray(top.get("formation"), "formation");
    require("formation", rules::formationCount(formation.size(), robots.size()));
    for (std::size_t i = 0; i < formation.size(); ++i) sc.formation.push_back(pair(formation[i], item("formation", i)));

    const json& edges = requireArray(top.get("edges"), "edges");
    require("edges", rules::edgeCount(edges.size()));
    const long long n = static_cast<long long>(robots.size());
    for (std::size_t e = 0; e < edges.size(); ++e) {
        const std::string path = item("edges", e);
        const json& ed = requireArray(edges[e], path);
        if (ed.size() != 2)
            throw InputError(path, "expected [j, i] (robot i observes robot j), got " + std::to_string(ed.size()) +
                                       " values");
        const long long j = Reader::asInteger(ed[0], item(path, 0));
        const long long i = Reader::asInteger(ed[1], item(path, 1));
        require(path, rules::edgeEnds(j, i, n));
        // Kept (the file still loads), as rules::edgeKind says; duplicates are validate()'s warning.
        if (rules::edgeKind({}, static_cast<int>(n), static_cast<int>(j - 1), static_cast<int>(i - 1)) ==
            rules::EdgeKind::IntoLeader)
            warnings.push_back(path + ": edge " + std::to_string(j) +
                               " -> 1 into the leader has no effect "
                               "(the leader follows d_1(t) and observes no robot)");
        sc.edges.push_back({static_cast<int>(j - 1), static_cast<int>(i - 1)});
    }

    {
        Reader lv(top.get("leader_velocity"), "leader_velocity", warnings);
        sc.leaderVelocity.x = lv.string("x");
        sc.leaderVelocity.y = lv.string("y");
        if (lv.has("bound")) {
            const double b = lv.number("bound");
            if (!(std::isfinite(b) && b >= 0.0 && b <= Limits::kMaxMagnitude))
                throw InputError("leader_velocity.bound",
                                 "must be a finite number in [0, 1e9] (a bound of ||d_1(t)||_inf), got " +
                                     formatValue(b));
            sc.leaderVelocity.bound = b;
        }
        lv.warnUnknown();
    }
    {
        Reader c(top.get("controller"), "controller", warnings);
        const std::string law = c.string("law");
        const ControlLaw* found = findLaw(law);
        if (!found)
            throw InputError("controller.law", "unknown law \"" + displayKey(law) + "\" (expected " + lawKeys() + ")");
        sc.controller.law = found->id();
        readParameters(c, "controller.", sc);
        if (c.has("rotation_divisions")) {
            const long long m = c.integer("rotation_divisions");
            require("controller.rotation_divisions", rules::rotationDivisions(m));
            // A version-1 reader ignores the key (with a warning) and would simulate m = 4.
            if (version < 2 && m != kPaperRotationDivisions)
                throw InputError("controller.rotation_divisions",
                                 std::to_string(m) + " needs \"version\": 2 (version 1 files have m = 4)");
            sc.controller.rotationDivisions = static_cast<int>(m);
        }
        c.warnUnknown();
    }
    {
        Reader a(top.get("collision_avoidance"), "collision_avoidance", warnings);
        sc.avoidance.enabled = a.boolean("enabled");
        readParameters(a, "collision_avoidance.", sc);
        a.warnUnknown();
    }
    {
        Reader s(top.get("simulation"), "simulation", warnings);
        const long long steps = s.integer("steps");
        require("simulation.steps", rules::steps(steps));
        sc.steps = static_cast<int>(steps);
        s.warnUnknown();
    }
    top.warnUnknown();
    return sc;
}

/// Builds the DOM like json::parse but keeps the JSON path of the value being
/// read (for error messages) and refuses nesting deeper than
/// Limits::kMaxJsonDepth or more than Limits::kMaxJsonValues values, so that
/// no input makes the parser or the DOM grow without bound.
class BoundedSax {
public:
    using number_integer_t = json::number_integer_t;
    using number_unsigned_t = json::number_unsigned_t;
    using number_float_t = json::number_float_t;
    using string_t = json::string_t;
    using binary_t = json::binary_t;

    explicit BoundedSax(json& root) : dom_(root, false) {}

    bool null() { return value() && dom_.null() && after(); }
    bool boolean(bool b) { return value() && dom_.boolean(b) && after(); }
    bool number_integer(number_integer_t v) { return value() && dom_.number_integer(v) && after(); }
    bool number_unsigned(number_unsigned_t v) { return value() && dom_.number_unsigned(v) && after(); }
    bool number_float(number_float_t v, const string_t& s) { return value() && dom_.number_float(v, s) && after(); }
    bool string(string_t& v) { return value() && dom_.string(v) && after(); }
    bool binary(binary_t& v) { return value() && dom_.binary(v) && after(); }
    bool start_object(std::size_t n) { return value() && open(false) && dom_.start_object(n); }
    bool key(string_t& k) {
        frames_.back().key = displayKey(k);
        return dom_.key(k);
    }
    bool end_object() { return dom_.end_object() && close(); }
    bool start_array(std::size_t n) { return value() && open(true) && dom_.start_array(n); }
    bool end_array() { return dom_.end_array() && close(); }
    bool parse_error(std::size_t, const std::string& token, const nlohmann::detail::exception& e) {
        std::string what = e.what();
        const auto pos = what.find("] ");
        if (what.rfind("[json.exception", 0) == 0 && pos != std::string::npos) what = what.substr(pos + 2);
        if (e.id == 406) {  // "number overflow parsing '1e400'": not representable as a finite double
            fail("must be a finite number, got " + token + " (out of range)");
        } else {
            fail("malformed JSON: " + what);
        }
        return false;
    }

    bool failed() const { return !message_.empty(); }
    const std::string& errorPath() const { return path_; }
    std::string errorMessage() const { return failed() ? message_ : "malformed JSON"; }

private:
    struct Frame {
        bool array = false;
        std::size_t index = 0;
        std::string key;
    };

    std::string path() const {
        std::string p;
        for (const Frame& f : frames_) {
            if (f.array)
                p += "[" + std::to_string(f.index) + "]";
            else if (!f.key.empty())
                p += (p.empty() ? "" : ".") + f.key;  // no key read yet: the object itself
        }
        return p;
    }
    void fail(std::string message) {
        if (failed()) return;
        path_ = path();
        message_ = std::move(message);
    }
    bool value() {
        if (++values_ > Limits::kMaxJsonValues) {
            fail("more than " + std::to_string(Limits::kMaxJsonValues) + " JSON values (limit)");
            return false;
        }
        return true;
    }
    bool after() {
        if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
        return true;
    }
    bool open(bool array) {
        if (static_cast<int>(frames_.size()) >= Limits::kMaxJsonDepth) {
            fail("nesting deeper than " + std::to_string(Limits::kMaxJsonDepth) + " levels (limit)");
            return false;
        }
        frames_.push_back({array, 0, {}});
        return true;
    }
    bool close() {
        frames_.pop_back();
        return after();
    }

    nlohmann::detail::json_sax_dom_parser<json> dom_;
    std::vector<Frame> frames_;
    long long values_ = 0;
    std::string path_;
    std::string message_;
};

}  // namespace

LoadedScenario parseScenario(const std::string& text) {
    if (text.size() > static_cast<std::size_t>(Limits::kMaxFileBytes))
        throw InputError("", "the text is larger than " + std::to_string(Limits::kMaxFileBytes >> 20) + " MiB");
    json root;
    BoundedSax sax(root);
    if (!json::sax_parse(text, &sax) || sax.failed()) throw InputError(sax.errorPath(), sax.errorMessage());
    LoadedScenario out;
    out.scenario = readScenario(root, out.warnings);
    for (const Diagnostic& d : requireValid(out.scenario)) out.warnings.push_back(d.text());
    return out;
}

LoadedScenario loadScenarioFile(const std::string& fileName) {
    std::error_code ec;
    const auto status = std::filesystem::status(fileName, ec);
    if (ec || !std::filesystem::exists(status)) throw InputError(fileName, "cannot open the file: it does not exist");
    if (std::filesystem::is_directory(status)) throw InputError(fileName, "is a directory, not a scenario file");
    if (!std::filesystem::is_regular_file(status)) throw InputError(fileName, "is not a regular file");
    std::ifstream in(fileName, std::ios::binary);
    if (!in) throw InputError(fileName, "cannot open the file for reading");
    in.seekg(0, std::ios::end);
    const auto size = in.tellg();
    if (size < 0) throw InputError(fileName, "cannot read the file (is it a directory?)");
    if (size > Limits::kMaxFileBytes)
        throw InputError(fileName,
                         "file is larger than " + std::to_string(Limits::kMaxFileBytes >> 20) + " MiB (limit)");
    in.seekg(0);
    std::string text(static_cast<std::size_t>(size), '\0');
    if (!in.read(text.data(), size)) throw InputError(fileName, "cannot read the file");
    try {
        LoadedScenario s = parseScenario(text);
        for (std::string& w : s.warnings) w = fileName + ": " + w;
        return s;
    } catch (const InputError& e) {
        throw InputError(e.path().empty() ? fileName : fileName + ": " + e.path(), e.message());
    }
}

std::string toJson(const Scenario& sc) {
    nlohmann::ordered_json j;
    j["format"] = kFormatTag;
    const bool paperRotation = sc.controller.rotationDivisions == kPaperRotationDivisions;
    j["version"] = paperRotation ? 1 : kFormatVersion;
    j["name"] = sc.name;
    auto robots = nlohmann::ordered_json::array();
    for (const RobotPose& r : sc.robots) robots.push_back({{"x", r.x}, {"y", r.y}, {"theta", r.theta}});
    j["robots"] = robots;
    auto formation = nlohmann::ordered_json::array();
    for (const Vec2& p : sc.formation) formation.push_back({p.x, p.y});
    j["formation"] = formation;
    auto edges = nlohmann::ordered_json::array();
    for (const Edge& e : sc.edges) edges.push_back({e.from + 1, e.to + 1});
    j["edges"] = edges;
    j["leader_velocity"] = {{"x", sc.leaderVelocity.x}, {"y", sc.leaderVelocity.y}};
    if (sc.leaderVelocity.bound) j["leader_velocity"]["bound"] = *sc.leaderVelocity.bound;  // only when declared
    j["controller"] = {{"law", lawOf(sc.controller).key()}};
    writeParameters(j["controller"], "controller.", sc);
    if (!paperRotation) j["controller"]["rotation_divisions"] = sc.controller.rotationDivisions;
    j["collision_avoidance"] = {{"enabled", sc.avoidance.enabled}};
    writeParameters(j["collision_avoidance"], "collision_avoidance.", sc);
    j["simulation"] = {{"steps", sc.steps}};
    // Names and expressions set through the API may hold invalid UTF-8: replace, never throw.
    return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace formation
