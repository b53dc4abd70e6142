#pragma once
// Small value types shared by the whole core.

#include <cmath>

namespace formation {

/// A vector of R^2 (position, velocity, desired offset).
struct Vec2 {
    double x = 0.0;
    double y = 0.0;

    friend Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
    friend Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
    friend Vec2 operator*(double c, Vec2 a) { return {c * a.x, c * a.y}; }
    Vec2& operator+=(Vec2 b) {
        x += b.x;
        y += b.y;
        return *this;
    }
    Vec2& operator-=(Vec2 b) {
        x -= b.x;
        y -= b.y;
        return *this;
    }
    friend bool operator==(Vec2 a, Vec2 b) { return a.x == b.x && a.y == b.y; }
};

/// Euclidean norm ||v||_2.
inline double norm2(Vec2 v) { return std::hypot(v.x, v.y); }
/// Infinity norm ||v|| = max(|v_1|, |v_2|) (the paper's ||.||).
inline double normInf(Vec2 v) { return std::fmax(std::fabs(v.x), std::fabs(v.y)); }

}  // namespace formation
