// libFuzzer target: the leader-velocity expressions (formation::Expression,
// checkExpression, sampleLeaderVelocity) on arbitrary text.
// Contract checked: compiling either succeeds or throws InputError naming the
// expression; evaluation never throws; checkExpression agrees with
// sampleLeaderVelocity about whether the samples are finite.

#include "formation/error.h"
#include "formation/expression.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace formation;
    const std::string text(reinterpret_cast<const char*>(data), size);
    constexpr int kSteps = 16;
    try {
        const Expression e("leader_velocity.x", text);
        for (double t : {0.0, 1.0, 7.0, 1e6, -3.5}) (void)e(t);
    } catch (const InputError& err) {
        if (err.path() != "leader_velocity.x") {
            std::fprintf(stderr, "error does not name the expression: %s\n", err.what());
            std::abort();
        }
    }
    const std::string check = checkExpression("leader_velocity.y", text, kSteps);
    bool sampled = true;
    try {
        const auto d = sampleLeaderVelocity({"0", text}, kSteps);
        for (const Vec2& v : d)
            if (!std::isfinite(v.x) || !std::isfinite(v.y)) std::abort();  // must have been refused
    } catch (const InputError&) {
        sampled = false;
    }
    if (sampled != check.empty()) {
        std::fprintf(stderr, "checkExpression and sampleLeaderVelocity disagree: '%s'\n", check.c_str());
        std::abort();
    }
    return 0;
}
