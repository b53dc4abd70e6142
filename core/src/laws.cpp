// The registry of the followers' laws and the parameters every law shares.
// A new law is one file like law_proposed.cpp plus one line here and in
// laws.h (docs/architecture.md, "A new law").

#include "formation/laws.h"

#include "formation/scenario.h"

#include <array>
#include <stdexcept>

namespace formation {

namespace {

const ParameterSpec kVBar{"vbar",
                          "controller.vbar",
                          "v\u0304",
                          " m",
                          "v\u0304: saturation bound of sat_v\u0304 in (6), the largest step length (m).",
                          0.001,
                          10,
                          0.01,
                          3,
                          [](const Scenario& s) { return s.controller.vbar; },
                          [](Scenario& s, double v) { s.controller.vbar = v; }};
const ParameterSpec kStep{"step",
                          "controller.step",
                          "s",
                          " m",
                          "s: step of the quantizer q in (8), the resolution of u_i1 (m).",
                          0.001,
                          5,
                          0.01,
                          3,
                          [](const Scenario& s) { return s.controller.step; },
                          [](Scenario& s, double v) { s.controller.step = v; }};
const ParameterSpec kKappaPhi{"kappa_phi",
                              "collision_avoidance.kappa_phi",
                              "\u03ba_\u03c6",
                              "",
                              "\u03ba_\u03c6: gain of the avoidance potential in (10).",
                              0.0001,
                              10,
                              0.005,
                              4,
                              [](const Scenario& s) { return s.avoidance.kappaPhi; },
                              [](Scenario& s, double v) { s.avoidance.kappaPhi = v; }};
const ParameterSpec kRadius{"radius",
                            "collision_avoidance.radius",
                            "r",
                            " m",
                            "r: radius of the neighbourhood N\u2032_i(x) in (10) (m).",
                            0.01,
                            100,
                            0.05,
                            3,
                            [](const Scenario& s) { return s.avoidance.radius; },
                            [](Scenario& s, double v) { s.avoidance.radius = v; }};

const std::array<const ParameterSpec*, 4> kShared{&kVBar, &kStep, &kKappaPhi, &kRadius};

const std::vector<const ControlLaw*>& registry() {
    static const std::vector<const ControlLaw*> laws{&laws::proposed(), &laws::existing()};
    return laws;
}

}  // namespace

std::span<const ControlLaw* const> allLaws() { return registry(); }

const ControlLaw& lawOf(Law law) {
    for (const ControlLaw* l : registry())
        if (l->id() == law) return *l;
    throw std::logic_error("lawOf: a Law without a registered ControlLaw");
}

const ControlLaw& lawOf(const ControllerParams& params) { return lawOf(params.law); }

const ControlLaw* findLaw(std::string_view key) {
    for (const ControlLaw* l : registry())
        if (key == l->key()) return l;
    return nullptr;
}

std::span<const ParameterSpec* const> sharedParameters() { return kShared; }

std::span<const ParameterSpec* const> allParameters() {
    static const std::vector<const ParameterSpec*> all = [] {
        std::vector<const ParameterSpec*> v;
        auto add = [&v](const ParameterSpec* p) {
            for (const ParameterSpec* q : v)
                if (std::string_view(q->key) == p->key) return;  // a parameter two laws read, once
            v.push_back(p);
        };
        for (const ControlLaw* l : registry())
            for (const ParameterSpec* p : l->parameters()) add(p);
        for (const ParameterSpec* p : kShared) add(p);
        return v;
    }();
    return all;
}

const ParameterSpec* findParameter(std::string_view key) {
    for (const ParameterSpec* p : allParameters())
        if (key == p->key) return p;
    return nullptr;
}

}  // namespace formation
