// Scenario format v1: round trip, paths in errors, warnings.
#include "formation/error.h"
#include "formation/scenario_io.h"

#include <gtest/gtest.h>

using namespace formation;

namespace {
std::string errorOf(const std::string& text) {
    try {
        parseScenario(text);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

std::string withReplaced(const std::string& from, const std::string& to) {
    std::string s = toJson(paperExample());
    const auto pos = s.find(from);
    EXPECT_NE(pos, std::string::npos) << from;
    return s.replace(pos, from.size(), to);
}
}  // namespace

TEST(ScenarioIo, RoundTripIsExact) {
    Scenario s = paperExample();
    s.robots[2].theta = 0.1 + 0.2;  // a value without a short decimal form
    s.controller.law = Law::Existing;
    s.avoidance.enabled = true;
    const LoadedScenario back = parseScenario(toJson(s));
    EXPECT_EQ(back.scenario, s);
    EXPECT_TRUE(back.warnings.empty());
}

TEST(ScenarioIo, EdgesAreOneBasedInTheFile) {
    const std::string json = toJson(paperExample());
    EXPECT_NE(json.find("\"edges\": [\n    [\n      1,\n      2\n    ]"), std::string::npos) << json;
}

TEST(ScenarioIo, ErrorsNameThePath) {
    EXPECT_EQ(errorOf(withReplaced("\"theta\": 0.5", "\"theta\": \"0.5\"")),
              "robots[4].theta: expected a number, got a string");
    EXPECT_EQ(errorOf(withReplaced("\"step\": 0.05", "\"step\": -0.05")),
              "controller.step: must be a finite number > 0, got -0.05");
    EXPECT_EQ(errorOf(withReplaced("\"law\": \"proposed\"", "\"law\": \"fancy\"")),
              "controller.law: unknown law \"fancy\" (expected \"proposed\" or \"existing\")");
    EXPECT_EQ(errorOf(withReplaced("\"version\": 1", "\"version\": 3")),
              "version: version 3 is newer than this program reads (2); update Formation Designer");
    EXPECT_EQ(errorOf("[1, 2]"), "not a scenario: the top level is an array, expected an object");
    EXPECT_EQ(errorOf("{\"a\": 1}"),
              "format: missing key: not a scenario file (expected \"formation-designer-scenario\")");
    EXPECT_NE(errorOf("{\"format\": ").find("malformed JSON: parse error at line 1"), std::string::npos);
    EXPECT_NE(
        errorOf(withReplaced("\"y\": \"0.03*sin(0.05*t)\"", "\"y\": \"0.03*sin(0.05*t\"")).find("leader_velocity.y: "),
        std::string::npos);
}

TEST(ScenarioIo, EdgeChecks) {
    const std::string base = toJson(paperExample());
    EXPECT_EQ(errorOf(withReplaced("[\n      3,\n      5\n    ]", "[\n      3,\n      9\n    ]")),
              "edges[4]: robot 9 does not exist (robots are 1..5)");
    EXPECT_EQ(errorOf(withReplaced("[\n      3,\n      5\n    ]", "[\n      5,\n      5\n    ]")),
              "edges[4]: self-loop on robot 5 is not allowed");
    const LoadedScenario dup =
        parseScenario(withReplaced("[\n      3,\n      5\n    ]", "[\n      1,\n      2\n    ]"));
    ASSERT_EQ(dup.warnings.size(), 1u);
    EXPECT_EQ(dup.warnings[0], "edges[4]: duplicate edge [1, 2] counts once");
}

TEST(ScenarioIo, UnknownKeysWarn) {
    const LoadedScenario s = parseScenario(withReplaced("\"name\":", "\"colour\": \"red\",\n  \"name\":"));
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_EQ(s.warnings[0], "colour: unknown key (ignored)");
}

TEST(ScenarioIo, SizesMustAgree) {
    EXPECT_EQ(errorOf(withReplaced("[\n      -0.8,\n      -0.6\n    ]\n  ]",
                                   "[\n      -0.8,\n      -0.6\n    ],\n [0, 0]\n  ]")),
              "formation: has 6 entries but there are 5 robots");
}

TEST(ScenarioIo, FileErrorsNameTheFile) {
    try {
        loadScenarioFile("/nonexistent/dir/x.json");
        FAIL();
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_EQ(what.rfind("/nonexistent/dir/x.json: cannot open", 0), 0u) << what;
    }
}

TEST(ScenarioIo, LeaderVelocityBoundIsOptional) {
    // Absent: loads unchanged and writes back without the key.
    const std::string plain = toJson(paperExample());
    EXPECT_EQ(plain.find("\"bound\""), std::string::npos);
    EXPECT_FALSE(parseScenario(plain).scenario.leaderVelocity.bound);
    EXPECT_EQ(toJson(parseScenario(plain).scenario), plain);
    // Declared: read, written back, equal.
    Scenario s = paperExample();
    s.leaderVelocity.bound = 0.035;
    const std::string text = toJson(s);
    EXPECT_NE(text.find("\"bound\": 0.035"), std::string::npos) << text;
    const LoadedScenario back = parseScenario(text);
    EXPECT_EQ(back.scenario, s);
    EXPECT_EQ(toJson(back.scenario), text);
    // A sample of d_1 above it, or a bad value: refused with the field named.
    s.leaderVelocity.bound = 0.025;  // 0.03 sin(0.05 t) reaches 0.03
    const std::string above = errorOf(toJson(s));
    EXPECT_NE(above.find("leader_velocity.bound"), std::string::npos) << above;
    EXPECT_NE(above.find("exceeds the declared bound 0.025"), std::string::npos) << above;
    EXPECT_EQ(above.find('\n'), std::string::npos);
    const std::string negative =
        errorOf(withReplaced("\"y\": \"0.03*sin(0.05*t)\"", "\"y\": \"0.03*sin(0.05*t)\", \"bound\": -1"));
    EXPECT_NE(negative.find("leader_velocity.bound"), std::string::npos) << negative;
}
