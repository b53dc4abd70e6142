// formation::rules::edgeKind: the one place that says which edges the
// designer adds and the file reader warns of (formation/rules.h).

#include "formation/rules.h"
#include "formation/scenario.h"
#include "formation/scenario_io.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>

using namespace formation;
using rules::EdgeKind;

TEST(EdgeKind, EachCaseInItsOrder) {
    const std::vector<Edge> edges{{0, 1}, {1, 2}};
    EXPECT_EQ(rules::edgeKind(edges, 3, 0, 2), EdgeKind::Ok);
    EXPECT_EQ(rules::edgeKind(edges, 3, 2, 1), EdgeKind::Ok);  // the reverse of an edge is another edge
    EXPECT_EQ(rules::edgeKind(edges, 3, 0, 3), EdgeKind::NoSuchRobot);
    EXPECT_EQ(rules::edgeKind(edges, 3, -1, 1), EdgeKind::NoSuchRobot);
    EXPECT_EQ(rules::edgeKind(edges, 3, 2, 2), EdgeKind::SelfLoop);
    EXPECT_EQ(rules::edgeKind(edges, 3, 0, 0), EdgeKind::SelfLoop);  // before "into the leader"
    EXPECT_EQ(rules::edgeKind(edges, 3, 2, 0), EdgeKind::IntoLeader);
    EXPECT_EQ(rules::edgeKind(edges, 3, 1, 2), EdgeKind::Duplicate);
}

TEST(EdgeKind, TheReaderKeepsAnEdgeIntoTheLeaderWithAWarning) {
    nlohmann::json file = nlohmann::json::parse(toJson(paperExample()));
    file["edges"].push_back({3, 1});  // robot 1 observes robot 3: the leader observes no robot
    const std::size_t k = file["edges"].size() - 1;
    const std::string text = file.dump();
    const LoadedScenario loaded = parseScenario(text);
    ASSERT_EQ(loaded.scenario.edges.size(), k + 1);
    const Edge e = loaded.scenario.edges[k];
    EXPECT_EQ(rules::edgeKind({}, loaded.scenario.robotCount(), e.from, e.to), EdgeKind::IntoLeader);
    ASSERT_EQ(loaded.warnings.size(), 1u);
    EXPECT_EQ(loaded.warnings[0], "edges[" + std::to_string(k) +
                                      "]: edge 3 -> 1 into the leader has no effect (the leader follows d_1(t) and "
                                      "observes no robot)");
}
