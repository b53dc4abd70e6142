// The robot commands: each reading written out by hand for the inputs (8)
// produces (m = 4, 8, 6; steps 0.05 and 0.001), and a replay of the CSV
// through model (1) (displacement() and wrapAngle() of robot_model.h only)
// equal (==) to the run's states in History.
#include "formation/commands.h"
#include "formation/generate.h"
#include "formation/history.h"
#include "formation/simulator.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <charconv>
#include <sstream>

using namespace formation;

TEST(CommandReading, EveryRowOfEight) {
    const double s = 0.05, q = kPi / 4.0;
    EXPECT_EQ(commandReading({0.0, 0.0, 0}, s, 4), "stand");
    EXPECT_EQ(commandReading({0.0, 0.0, 1}, s, 4), "stand");
    EXPECT_EQ(commandReading({0.1, 0.0, 0}, s, 4), "walk straight 0.10 m");
    EXPECT_EQ(commandReading({-0.05, 0.0, 0}, s, 4), "walk straight -0.05 m (backwards)");
    EXPECT_EQ(commandReading({0.1, 0.0, 1}, s, 4), "walk lateral 0.10 m (to the right)");
    EXPECT_EQ(commandReading({-0.15000000000000002, 0.0, 1}, s, 4), "walk lateral -0.15 m (to the left)");
    EXPECT_EQ(commandReading({0.0, q, 0}, s, 4), "rotate +45\u00b0");
    EXPECT_EQ(commandReading({0.1, q, 0}, s, 4), "rotate +45\u00b0, walk straight 0.10 m");
    EXPECT_EQ(commandReading({0.1, q, 1}, s, 4), "rotate +45\u00b0, walk lateral 0.10 m (to the right)");
    EXPECT_EQ(commandReading({-0.05, q, 0}, s, 4), "rotate +45\u00b0, walk straight -0.05 m (backwards)");
}

TEST(CommandReading, RotationStepPiOverMAndFineSteps) {
    EXPECT_EQ(commandReading({0.0, 1 * (kPi / 8), 0}, 0.05, 8), "rotate +22.5\u00b0");
    EXPECT_EQ(commandReading({0.0, 3 * (kPi / 8), 0}, 0.05, 8), "rotate +67.5\u00b0");
    EXPECT_EQ(commandReading({0.0, 2 * (kPi / 6), 0}, 0.05, 6), "rotate +60\u00b0");
    EXPECT_EQ(commandReading({0.0, 1 * (kPi / 1024), 0}, 0.05, 1024), "rotate +0.17578125\u00b0");
    EXPECT_EQ(commandReading({0.0, 1 * (kPi / 14), 0}, 0.05, 14), "rotate +12.857143\u00b0");
    EXPECT_EQ(commandReading({0.003, 0.0, 0}, 0.001, 4), "walk straight 0.003 m");
    EXPECT_EQ(commandReading({0.075, 0.0, 1}, 0.025, 4), "walk lateral 0.075 m (to the right)");
}

namespace {

double number(const std::string& s) {
    double v = 0.0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    EXPECT_TRUE(r.ec == std::errc() && r.ptr == s.data() + s.size()) << "'" << s << "'";
    return v;
}

void replayEqualsRun(const Scenario& sc) {
    History history;
    SimulationOptions options;
    options.twin = false;
    simulate(sc, options, {&history});
    std::ostringstream csv, json;
    writeCommands(sc, -1, &csv, &json);
    const int n = sc.robotCount();
    std::vector<RobotPose> pose(sc.robots);
    for (RobotPose& p : pose) p.theta = wrapAngle(p.theta);
    std::istringstream in(csv.str());
    std::string line;
    std::getline(in, line);
    ASSERT_EQ(line, "t,robot,u1,u2,u3,reading");
    long long rows = 0;
    while (std::getline(in, line)) {
        std::vector<std::string> f;
        std::size_t start = 0;
        for (int k = 0; k < 5; ++k) {
            const std::size_t comma = line.find(',', start);
            f.push_back(line.substr(start, comma - start));
            start = comma + 1;
        }
        const int t = static_cast<int>(number(f[0])), i = static_cast<int>(number(f[1])) - 1;
        const Input u{number(f[2]), number(f[3]), static_cast<int>(number(f[4]))};
        ASSERT_EQ(line.substr(start),
                  "\"" + commandReading(u, sc.controller.step, sc.controller.rotationDivisions) + "\"");
        const Input h = history.input(t, i);
        ASSERT_TRUE(h.u1 == u.u1 && h.u2 == u.u2 && h.u3 == u.u3) << "t=" << t << " robot " << i + 1;
        ASSERT_TRUE(history.x(t, i) == pose[i].x && history.y(t, i) == pose[i].y &&
                    history.theta(t, i) == pose[i].theta)
            << "t=" << t << " robot " << i + 1;
        const Vec2 g = displacement(pose[i].theta, u);  // (1)
        pose[i] = {pose[i].x + g.x, pose[i].y + g.y, wrapAngle(pose[i].theta + u.u2)};
        ++rows;
    }
    EXPECT_EQ(rows, static_cast<long long>(n) * sc.steps);
    for (int i = 0; i < n; ++i)
        EXPECT_TRUE(history.x(sc.steps, i) == pose[i].x && history.y(sc.steps, i) == pose[i].y &&
                    history.theta(sc.steps, i) == pose[i].theta);
    const nlohmann::json j = nlohmann::json::parse(json.str());
    EXPECT_EQ(j["format"], "formation-commands");
    EXPECT_EQ(j["robots"], n);
    EXPECT_EQ(j["steps"], sc.steps);
    EXPECT_EQ(j["rotation_divisions"], sc.controller.rotationDivisions);
    ASSERT_EQ(j["commands"].size(), static_cast<std::size_t>(rows));
    const nlohmann::json& last = j["commands"].back();
    EXPECT_EQ(last["t"], sc.steps - 1);
    EXPECT_EQ(last["robot"], n);
    EXPECT_EQ(last["u1"].get<double>(), history.input(sc.steps - 1, n - 1).u1);
    EXPECT_EQ(j["start"][1]["theta"].get<double>(), history.theta(0, 1));
}

}  // namespace

TEST(Commands, ReplayThroughModelOneEqualsTheRun) {
    Scenario sc = paperExample();
    replayEqualsRun(sc);
    sc.controller.rotationDivisions = 8;
    replayEqualsRun(sc);
    sc.robots[2].theta = 5.0;  // a start heading outside (-pi, pi]: the run starts from wrap(5)
    replayEqualsRun(sc);
    GenerateOptions g;
    g.robots = 60;
    g.seed = 4;
    Scenario big = generateScenario(g);
    big.steps = 50;
    replayEqualsRun(big);
}
