// d_1(t) from muparser expressions.
#include "formation/error.h"
#include "formation/expression.h"

#include <gtest/gtest.h>

using namespace formation;

TEST(Expression, EvaluatesInT) {
    Expression e("leader_velocity.y", "0.03*sin(0.05*t)");
    EXPECT_DOUBLE_EQ(e(10.0), 0.03 * std::sin(0.5));
    Expression f("x", "sqrt(t) + exp(0)");
    EXPECT_DOUBLE_EQ(f(4.0), 3.0);
    Expression g("x", "pi + e");  // full double precision (muparser's own _pi is shorter)
    EXPECT_DOUBLE_EQ(g(0.0), 3.14159265358979323846 + 2.71828182845904523536);
}

TEST(Expression, SyntaxErrorNamesExpressionAndPosition) {
    try {
        Expression e("leader_velocity.x", "0.02*(t");
        FAIL();
    } catch (const InputError& err) {
        EXPECT_EQ(err.path(), "leader_velocity.x");
        EXPECT_NE(err.message().find("in '0.02*(t'"), std::string::npos) << err.what();
        EXPECT_NE(err.message().find("position"), std::string::npos) << err.what();
    }
    EXPECT_THROW(Expression("x", "foo(t)"), InputError);
    EXPECT_THROW(Expression("x", "u + 1"), InputError);
    EXPECT_THROW(Expression("x", "   "), InputError);
    EXPECT_THROW(Expression("x", "1, 2"), InputError);
}

TEST(Expression, FirstNonFiniteTimeIsReported) {
    LeaderVelocity v{"0.02", "1/(t-3)"};
    try {
        sampleLeaderVelocity(v, 10);
        FAIL();
    } catch (const InputError& err) {
        EXPECT_EQ(err.path(), "leader_velocity.y");
        EXPECT_NE(err.message().find("not finite at t = 3"), std::string::npos) << err.what();
    }
    EXPECT_EQ(checkExpression("x", "1/(t-5)", 5), "");  // t = 0..4 only
    EXPECT_NE(checkExpression("x", "1/(t-5)", 6).find("not finite at t = 5"), std::string::npos);
    EXPECT_NE(checkExpression("x", "sqrt(t-5)", 6).find("not finite at t = 0"), std::string::npos);
    EXPECT_EQ(checkExpression("x", "sqrt(t)", 100), "");
}

TEST(Expression, SamplesHorizon) {
    const auto d = sampleLeaderVelocity({"0.02", "0.03*sin(0.05*t)"}, 120);
    ASSERT_EQ(d.size(), 120u);
    EXPECT_DOUBLE_EQ(d[0].x, 0.02);
    EXPECT_DOUBLE_EQ(d[119].y, 0.03 * std::sin(0.05 * 119));
}
