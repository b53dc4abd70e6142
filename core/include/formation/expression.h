#pragma once
// The leader velocity d_1(t) of eq. (9) from two muparser expressions in t.

#include "formation/scenario.h"

#include <memory>
#include <string>
#include <vector>

namespace formation {

/// One compiled expression in the variable t. Not thread-safe; cheap to build.
class Expression {
public:
    /// Compiles `text`; throws InputError(name, "... at position P in 'text'").
    Expression(std::string name, const std::string& text);
    ~Expression();
    Expression(Expression&&) noexcept;
    Expression& operator=(Expression&&) noexcept;
    Expression(const Expression&) = delete;
    Expression& operator=(const Expression&) = delete;

    /// Value at t; may be non-finite (see sampleLeaderVelocity).
    double operator()(double t) const;
    const std::string& name() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// Checks one expression alone (for live validation in the GUI): empty string
/// when it compiles and is finite for t = 0..steps-1, else the error text.
std::string checkExpression(const std::string& name, const std::string& text, int steps);

/// d_1(t) for t = 0..count-1. Throws InputError naming the expression
/// ("leader_velocity.x") and the first t where it is not finite.
std::vector<Vec2> sampleLeaderVelocity(const LeaderVelocity& velocity, int count);

}  // namespace formation
