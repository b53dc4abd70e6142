#include "formation/expression.h"

#include "formation/error.h"

#include <muParser.h>

#include <cctype>
#include <cmath>
#include <sstream>

namespace formation {

namespace {

/// The expression as quoted in messages: control characters (NUL too) escaped.
std::string shown(const std::string& text) { return escapeControlCharacters(text, "\\x"); }

/// Index of an assignment operator ('=', '+=', ...) in `text`, else npos.
/// muparser would let an expression assign to t; comparisons stay allowed.
std::size_t assignmentAt(const std::string& text) {
    for (std::size_t k = 0; k < text.size(); ++k) {
        if (text[k] != '=') continue;
        if (k + 1 < text.size() && text[k + 1] == '=') {
            ++k;
            continue;
        }  // "=="
        if (k > 0 && (text[k - 1] == '<' || text[k - 1] == '>' || text[k - 1] == '!')) continue;
        return k > 0 && std::string("+-*/").find(text[k - 1]) != std::string::npos ? k - 1 : k;
    }
    return std::string::npos;
}

/// muparser's message without its own 0-based " at position N" (we add a 1-based one).
std::string withoutPosition(std::string msg) {
    for (const char* marker : {" found at position ", " at position "}) {
        const auto p = msg.find(marker);
        if (p == std::string::npos) continue;
        auto end = p + std::char_traits<char>::length(marker);
        while (end < msg.size() && std::isdigit(static_cast<unsigned char>(msg[end]))) ++end;
        if (end < msg.size() && msg[end] == '.') ++end;
        msg.erase(p, end - p);
        break;
    }
    while (!msg.empty() && (msg.back() == '.' || msg.back() == ' ')) msg.pop_back();
    return msg;
}

}  // namespace

struct Expression::Impl {
    std::string name;
    std::string text;
    double t = 0.0;
    mu::Parser parser;
};

Expression::Expression(std::string name, const std::string& text) : impl_(std::make_unique<Impl>()) {
    impl_->name = std::move(name);
    impl_->text = text;
    if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw InputError(impl_->name, "expression is empty");
    if (text.size() > static_cast<std::size_t>(Limits::kMaxExpressionLength))
        throw InputError(impl_->name, "expression is longer than " + std::to_string(Limits::kMaxExpressionLength) +
                                          " characters (limit)");
    if (const std::size_t at = assignmentAt(text); at != std::string::npos)
        throw InputError(impl_->name, "assignment '=' is not allowed (use '==' to compare) at position " +
                                          std::to_string(at + 1) + " in '" + shown(text) + "'");
    try {
        impl_->parser.DefineVar("t", &impl_->t);
        // muparser names them _pi and _e; users write pi and e.
        impl_->parser.DefineConst("pi", 3.14159265358979323846);
        impl_->parser.DefineConst("e", 2.71828182845904523536);
        impl_->parser.SetExpr(text);
        impl_->parser.Eval();  // forces the parse: syntax and unknown names fail here
        if (impl_->parser.GetNumResults() != 1)
            throw InputError(impl_->name, "expression '" + shown(text) + "' gives " +
                                              std::to_string(impl_->parser.GetNumResults()) + " values, expected one");
    } catch (const mu::Parser::exception_type& e) {
        std::ostringstream msg;
        msg << withoutPosition(e.GetMsg());
        if (e.GetPos() >= 0) msg << " at position " << e.GetPos() + 1;
        msg << " in '" << shown(text) << "'";
        throw InputError(impl_->name, msg.str());
    }
}

Expression::~Expression() = default;
Expression::Expression(Expression&&) noexcept = default;
Expression& Expression::operator=(Expression&&) noexcept = default;

double Expression::operator()(double t) const {
    impl_->t = t;
    try {
        return impl_->parser.Eval();
    } catch (const mu::Parser::exception_type&) {
        return std::nan("");
    }
}

const std::string& Expression::name() const { return impl_->name; }

namespace {
std::string formatT(int t) { return std::to_string(t); }

void requireFinite(const Expression& e, const std::string& text, int count, std::vector<double>& out) {
    // Bounds the evaluation time: the cost of one evaluation grows with the text.
    const long long work = static_cast<long long>(text.size()) * std::max(count, 1);
    if (work > Limits::kMaxExpressionWork)
        throw InputError(e.name(), "expression of " + std::to_string(text.size()) + " characters over " +
                                       std::to_string(count) + " steps is too costly (limit: characters x steps <= " +
                                       std::to_string(Limits::kMaxExpressionWork) + ")");
    out.resize(static_cast<std::size_t>(count));
    for (int t = 0; t < count; ++t) {
        const double v = e(static_cast<double>(t));
        if (!std::isfinite(v))
            throw InputError(e.name(), "expression '" + shown(text) + "' is not finite at t = " + formatT(t) +
                                           " (value " + std::to_string(v) + ")");
        out[static_cast<std::size_t>(t)] = v;
    }
}
}  // namespace

std::string checkExpression(const std::string& name, const std::string& text, int steps) {
    try {
        Expression e(name, text);
        std::vector<double> values;
        requireFinite(e, text, std::max(steps, 1), values);
        return {};
    } catch (const InputError& err) {
        return err.what();
    }
}

std::vector<Vec2> sampleLeaderVelocity(const LeaderVelocity& velocity, int count) {
    Expression ex("leader_velocity.x", velocity.x);
    Expression ey("leader_velocity.y", velocity.y);
    std::vector<double> vx, vy;
    requireFinite(ex, velocity.x, count, vx);
    requireFinite(ey, velocity.y, count, vy);
    std::vector<Vec2> d(static_cast<std::size_t>(count));
    for (std::size_t t = 0; t < d.size(); ++t) d[t] = {vx[t], vy[t]};
    return d;
}

}  // namespace formation
