// docs/errors.md, the C++ table, run row by row. A row's case is its own (its id names it below) or that
// of the family that reads all it needs from the row (`families`); the case makes the calls the row
// describes, and the row's outcome is checked against what happened:
//   raises <Type>: "<fragment>"  each call throws exactly <Type> (its dynamic type) and what() contains the
//                                fragment;
//   converted: <what happens>    the calls return, and the case CHECKs what they returned.
// Rows of one shape share a generator, parameterised by entry point and bad input: `on` (a validator or
// accessor of one value), `with` (a valid struct with one bad field), `build` (a Mechanism with one bad
// part), `batch` (a batch entry point with one bad argument), `angles`, `path`, `pins_with` and
// `tolerance_of`. Some read the row: `cast<E>` takes the enum value from the row's `static_cast<E>(n)`,
// `to_string_of_cast` the enum and the value, `each_paper_function` and `each_paper_function_non_finite`
// call every entry point the row names, `each` holds several calls to the row's fragment. The fragment
// always comes from the row. Both directions fail: a row without a case (or with two), and a case or a
// family without a row. A third test lists the public entry points of cpp/include/asmkin/*.hpp (not
// detail/) and requires each to appear in some row's entry-point column. Expected values are written from
// the headers' contracts and by hand (no call to the code under test computes an expected value).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <typeindex>
#include <typeinfo>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "asmkin/asmkin.hpp"
#include "asmkin/workspace.hpp"
#include "test_support.hpp"

#ifndef ASMKIN_SOURCE_DIR
#error "tests/cpp/CMakeLists.txt defines ASMKIN_SOURCE_DIR, the source tree that holds docs/errors.md"
#endif

using namespace asmkin;
using asmkin_test::Parts;

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

// ---- docs/errors.md ----------------------------------------------------------------------------------

std::string read_text(const std::filesystem::path& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot read " + path.string());
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

struct Row {
    std::string id, entry, input, outcome;
};

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t");
    const auto e = s.find_last_not_of(" \t\r");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

// The rows of the "## C++" section: lines "| C-<n> | entry | input | outcome |" up to the next "## ".
std::vector<Row> cpp_rows() {
    std::istringstream text(read_text(std::filesystem::path(ASMKIN_SOURCE_DIR) / "docs" / "errors.md"));
    std::vector<Row> rows;
    bool in_section = false;
    for (std::string line; std::getline(text, line);) {
        if (line.rfind("## ", 0) == 0) in_section = line.rfind("## C++", 0) == 0;
        if (!in_section || line.rfind("| C-", 0) != 0) continue;
        std::vector<std::string> cells;
        std::istringstream row(line.substr(1));
        for (std::string cell; std::getline(row, cell, '|');) cells.push_back(trim(cell));
        if (!cells.empty() && cells.back().empty()) cells.pop_back();
        if (cells.size() != 4) throw std::runtime_error("docs/errors.md: not 4 cells: " + line);
        rows.push_back({cells[0], cells[1], cells[2], cells[3]});
    }
    return rows;
}

const std::vector<Row>& rows() {
    static const std::vector<Row> r = cpp_rows();
    return r;
}

// ---- case generators -----------------------------------------------------------------------------------

// One call of a case. Its message must hold the row's fragment, or `fragment` where the row names one
// argument of several (every case makes at least one call held to the row's own fragment).
struct Call {
    std::function<void()> run;
    std::optional<std::string> fragment;
};

// A case: one call that ignores its row, one that takes its input from the row's cells, or several calls
// (an entry point each, a bad value each) built from the row.
struct Case {
    template <class F>
    Case(F f) {  // NOLINT(google-explicit-constructor): the registry below lists lambdas and generators alike
        if constexpr (std::is_invocable_v<F>) {
            calls = [f](const Row&) { return std::vector<Call>{{f, std::nullopt}}; };
        } else if constexpr (std::is_void_v<std::invoke_result_t<F, const Row&>>) {
            calls = [f](const Row& row) { return std::vector<Call>{{[f, &row] { f(row); }, std::nullopt}}; };
        } else {
            calls = f;
        }
    }
    std::function<std::vector<Call>(const Row&)> calls;
};

// The names in the row's entry-point column.
std::vector<std::string> row_entry_points(const Row& row) {
    static const std::regex quoted("`([^`]+)`");
    std::vector<std::string> out;
    for (std::sregex_iterator it(row.entry.begin(), row.entry.end(), quoted), end; it != end; ++it)
        out.push_back((*it)[1]);
    return out;
}

// The enums a row's bad input can cast to, by their name in `static_cast<Name>(n)`, each with its
// to_string where it has one.
template <class E, class = void>
struct has_to_string : std::false_type {};
template <class E>
struct has_to_string<E, std::void_t<decltype(to_string(E()))>> : std::true_type {};
struct EnumInfo {
    std::string name;
    std::function<std::string(int)> to_string;
};
template <class E>
std::pair<const std::type_index, EnumInfo> enum_info(const char* name) {
    if constexpr (has_to_string<E>::value)
        return {typeid(E), {name, [](int v) { return to_string(static_cast<E>(v)); }}};
    return {typeid(E), {name, nullptr}};
}
#define ASMKIN_ENUM(E) enum_info<E>(#E)
const std::map<std::type_index, EnumInfo> enums = {
    ASMKIN_ENUM(Axis),         ASMKIN_ENUM(Cylinder),     ASMKIN_ENUM(LimitKind),    ASMKIN_ENUM(Limits),
    ASMKIN_ENUM(Mode),         ASMKIN_ENUM(RangeEnd),     ASMKIN_ENUM(PitchPolicy),  ASMKIN_ENUM(Unreachable),
    ASMKIN_ENUM(PinDimension), ASMKIN_ENUM(Distribution), ASMKIN_ENUM(SampleStatus), ASMKIN_ENUM(Joint),
    ASMKIN_ENUM(Sampling),     ASMKIN_ENUM(JacobianWrt)};
#undef ASMKIN_ENUM

// The (enum name, value) of a row's bad input `static_cast<Name>(n)`.
std::pair<std::string, int> row_cast(const Row& row) {
    static const std::regex cast(R"(static_cast<(\w+)>\((-?\d+)\))");
    std::smatch m;
    if (!std::regex_search(row.input, m, cast))
        throw std::logic_error(row.id + ": no `static_cast<E>(n)` in " + row.input);
    return {m[1], std::stoi(m[2])};
}

// A call of `f` with the value outside E that the row's bad input names, as a caller (or a binding) can
// cast from an int.
template <class E, class F>
Case cast(F f) {
    return [f](const Row& row) {
        const auto [name, value] = row_cast(row);
        if (name != enums.at(typeid(E)).name) throw std::logic_error(row.id + ": the row casts to " + name);
        f(static_cast<E>(value));
    };
}

// to_string of the enum value the row's bad input names; a converted row quotes the string it gives.
void to_string_of_cast(const Row& row) {
    const auto [name, value] = row_cast(row);
    for (const auto& [type, info] : enums) {
        if (info.name != name || !info.to_string) continue;
        const std::string s = info.to_string(value);
        if (row.outcome.rfind("converted: ", 0) == 0) CHECK(asmkin_test::contains(row.outcome, '"' + s + '"'));
        return;
    }
    throw std::logic_error(row.id + ": no enum with a to_string named " + name);
}

// Several calls, each held to the row's fragment.
Case each(const std::vector<std::function<void()>>& runs) {
    return [runs](const Row&) {
        std::vector<Call> calls;
        calls.reserve(runs.size());
        for (const auto& run : runs) calls.push_back({run, std::nullopt});
        return calls;
    };
}

// A copy of `value` with one field set: a valid object made bad in one place.
template <class T, class Field, class V>
T with(T value, Field T::*field, V v) {
    value.*field = v;
    return value;
}

// A validator or accessor called on one value.
template <class T, class R>
Case on(T value, R (T::*method)() const) {
    return [value, method] { (value.*method)(); };
}

// A Mechanism of the suite's paper-like design (test_support.hpp) with one change to its parts.
Case build(void (*change)(Parts&)) {
    return [change] {
        Parts p = asmkin_test::paper_like_parts();
        change(p);
        p.make();
    };
}

// CHECKs O5 of ⁰T₅ at φ = 3 with the other joints 0 (eqs. (2)-(5) by hand), for the chain L.
void check_o5_at_phi_3(const Eigen::Matrix4d& T, const ChainLengths& L) {
    CHECK(std::abs(T(0, 3) - (L.l1 + L.l2 + (L.l3 + L.l4) * std::cos(3.0))) < 1e-15);
    CHECK(std::abs(T(1, 3) - (L.l3 + L.l4) * std::sin(3.0)) < 1e-15);
}

// The suite's design, and the same with bore and rod diameters.
Mechanism design() { return asmkin_test::paper_like_parts().make(); }
Mechanism with_diameters() {
    Parts p = asmkin_test::paper_like_parts();
    p.cylinder.bore_diameter = 0.04;
    p.cylinder.rod_diameter = 0.02;
    return p.make();
}
// The paper's functions by name: each takes its geometry from the parts of a design and, but for the
// functions of the geometry alone, one angle or Δ, named `arg` in its messages.
struct PaperFunction {
    const char* arg;
    std::function<double(const Parts&, double)> call;
};
template <class G>
const G& geometry(const Parts& p) {
    if constexpr (std::is_same_v<G, SteerGeometry>) return p.steer;
    if constexpr (std::is_same_v<G, RearPitchGeometry>) return p.rear;
    if constexpr (std::is_same_v<G, FrontPitchGeometry>) return p.front;
}
template <class G>
PaperFunction paper_function(double (*f)(const G&, double), const char* arg) {
    return {arg, [f](const Parts& p, double x) { return f(geometry<G>(p), x); }};
}
template <class G>
PaperFunction paper_function(double (*f)(const G&), const char* arg) {
    return {arg, [f](const Parts& p, double) { return f(geometry<G>(p)); }};
}
// The functions of both namespaces, each name written once.
// clang-format off
#define ASMKIN_PRINTED_AND_CORRECTED(name, arg)                            \
    {"paper::printed::" #name, paper_function(paper::printed::name, arg)}, \
    {"paper::corrected::" #name, paper_function(paper::corrected::name, arg)}
// clang-format on
const std::map<std::string, PaperFunction>& paper_functions() {
    static const std::map<std::string, PaperFunction> f = {
        ASMKIN_PRINTED_AND_CORRECTED(eq11_bc_squared, "phi"),
        ASMKIN_PRINTED_AND_CORRECTED(eq12_ad_squared, "phi"),
        ASMKIN_PRINTED_AND_CORRECTED(eq13_neutral_squared, nullptr),
        ASMKIN_PRINTED_AND_CORRECTED(eq14_lhs, "delta_bc"),
        ASMKIN_PRINTED_AND_CORRECTED(eq14_rhs, "phi"),
        ASMKIN_PRINTED_AND_CORRECTED(eq15_beta1, nullptr),
        ASMKIN_PRINTED_AND_CORRECTED(eq16_lhs, "delta_ad"),
        ASMKIN_PRINTED_AND_CORRECTED(eq16_rhs, "phi"),
        ASMKIN_PRINTED_AND_CORRECTED(eq17_beta2, nullptr),
        ASMKIN_PRINTED_AND_CORRECTED(eq23_lhs, "delta_ef"),
        ASMKIN_PRINTED_AND_CORRECTED(eq23_rhs, "theta_r"),
        ASMKIN_PRINTED_AND_CORRECTED(eq24_alpha1, nullptr),
        ASMKIN_PRINTED_AND_CORRECTED(eq27_lhs, "delta_cd"),
        ASMKIN_PRINTED_AND_CORRECTED(eq27_rhs, "theta_f"),
        {"paper::corrected::eq27_alpha2", paper_function(paper::corrected::eq27_alpha2, nullptr)},
    };
    return f;
}
#undef ASMKIN_PRINTED_AND_CORRECTED

// Each paper function of the row's entry-point column, on the test design's parts with one change and
// `x` as its argument.
Case each_paper_function(void (*change)(Parts&), double x) {
    return [change, x](const Row& row) {
        Parts p = asmkin_test::paper_like_parts();
        change(p);
        std::vector<Call> calls;
        for (const std::string& name : row_entry_points(row)) {
            const PaperFunction f = paper_functions().at(name);
            calls.push_back({[f, p, x] { f.call(p, x); }, std::nullopt});
        }
        return calls;
    };
}

// Each paper function of the row's entry-point column refuses NaN and inf in its argument, naming it; the
// first one's NaN is the row's fragment.
std::vector<Call> each_paper_function_non_finite(const Row& row) {
    const Parts p = asmkin_test::paper_like_parts();
    std::vector<Call> calls;
    for (const std::string& name : row_entry_points(row)) {
        const PaperFunction f = paper_functions().at(name);
        for (const double x : {nan, inf}) {
            const std::string fragment =
                std::string(f.arg) + (std::isnan(x) ? " = nan" : " = inf") + ": must be finite";
            calls.push_back({[f, p, x] { f.call(p, x); }, calls.empty() ? std::nullopt : std::optional(fragment)});
        }
    }
    return calls;
}

const CylinderSpec spec_d{0.15, 0.053, 0.04, 0.02};
const OrientationIKOptions nearest_orientation =
    with(OrientationIKOptions(), &OrientationIKOptions::on_unreachable, Unreachable::nearest);
const PositionIKOptions nearest_position =
    with(PositionIKOptions(), &PositionIKOptions::on_unreachable, Unreachable::nearest);

JointAngles q(double theta_r, double phi, double psi, double theta_f) { return {theta_r, phi, psi, theta_f}; }

Eigen::VectorXd vec(const std::vector<double>& x) {
    return Eigen::VectorXd::Map(x.data(), static_cast<Eigen::Index>(x.size()));
}

WorkspaceGrid grid(std::size_t n_steer, std::size_t n_rear, std::size_t n_front, std::size_t n_roll = 1) {
    WorkspaceGrid g;
    g.n_steer = n_steer;
    g.n_rear = n_rear;
    g.n_front = n_front;
    g.n_roll = n_roll;
    return g;
}
// workspace of the test design on `g`, into room for the points of a 3 × 3 × 3 grid.
void workspace_3x3x3(const WorkspaceGrid& g, unsigned threads = 0, const Progress& progress = {}) {
    std::vector<double> points(std::size_t{27} * 3);
    workspace(design(), g, points.data(), nullptr, nullptr, threads, progress);
}
WorkspaceGrid rolled(double lo, double hi) {
    return with(grid(3, 3, 3), &WorkspaceGrid::roll, std::array<double, 2>{lo, hi});
}

// articulated_path of the test design with these time, steer and speed samples.
std::function<void()> path(const std::vector<double>& t, const std::vector<double>& phi,
                           const std::vector<double>& speed, PlanarPose start = {}, int substeps = 10,
                           Limits check = Limits::raise) {
    return [=] { articulated_path(design(), vec(t), vec(phi), vec(speed), start, substeps, check); };
}

// joint_angle_batch of the test design on these lengths.
std::function<void()> angles(Cylinder cylinder, const std::vector<double>& lengths, Limits policy = Limits::raise,
                             const char* name = "length") {
    return [=] {
        std::vector<double> out(lengths.size());
        joint_angle_batch(design(), cylinder, lengths.data(), lengths.size(), out.data(), policy, name);
    };
}

// steer_angle_batch of the test design on one pair of lengths: BC's at φ = 0.2 and `left`.
std::function<void()> steer_angle(double left) {
    return [left] {
        const Mechanism m = design();
        const double right = m.linkage(Cylinder::steer_right).length(0.2);
        double phi = 0.0;
        steer_angle_batch(m, &right, &left, 1, &phi);
    };
}

// The test design's pin dimensions with the one of `dimension` set.
PinDimensions pins_with(PinDimension dimension, double value) {
    PinDimensions d = pin_dimensions(design());
    d[static_cast<std::size_t>(dimension)] = value;
    return d;
}

// Two designs for batch_ranges: the test design's pins, then the same with one dimension set.
std::vector<double> two_designs(PinDimension dimension, double value) {
    const PinDimensions a = pin_dimensions(design()), b = pins_with(dimension, value);
    std::vector<double> out(a.begin(), a.end());
    out.insert(out.end(), b.begin(), b.end());
    return out;
}

// No tolerances, but this one on `dimension`.
PinTolerances tolerance_of(PinDimension dimension, double tolerance,
                           Distribution distribution = Distribution::uniform) {
    PinTolerances t{};
    t[static_cast<std::size_t>(dimension)] = {tolerance, distribution};
    return t;
}

// The arguments of the batch entry points for n neutral configurations, with room for every output. A
// row changes one of them (a value, a null pointer, the check) and calls one entry point with them.
struct BatchArgs {
    explicit BatchArgs(std::size_t n_) : n(n_) {}
    BatchArgs(const BatchArgs&) = delete;  // the pointers below point into this object
    BatchArgs& operator=(const BatchArgs&) = delete;
    std::size_t n;
    std::vector<double> theta_r = std::vector<double>(n), phi = theta_r, psi = theta_r, theta_f = theta_r;
    std::vector<double> pose = std::vector<double>(6 * n), point = std::vector<double>(3 * n);
    // The rear poses (6 values a configuration) or the points (3), all 0 but `value` at `index`.
    const double* pose_with(std::size_t index, double value) {
        pose[index] = value;
        return pose.data();
    }
    const double* point_with(std::size_t index, double value) {
        point[index] = value;
        return point.data();
    }
    std::vector<double> out = std::vector<double>(80 * n);  // n frames of 5 4×4 matrices, the largest output
    std::array<std::vector<double>, 4> lengths{theta_r, theta_r, theta_r, theta_r};
    JointArrays q{theta_r.data(), phi.data(), psi.data(), theta_f.data()};
    const double* rear_pose = nullptr;
    const double* points = nullptr;
    double* output = out.data();
    std::array<double*, 4> length_out{lengths[0].data(), lengths[1].data(), lengths[2].data(), lengths[3].data()};
    Limits check = Limits::raise;
};

void forward_of(const BatchArgs& a) { forward_batch(design(), a.q, a.rear_pose, a.n, a.output, a.check); }
void jacobian_of(const BatchArgs& a) { jacobian_batch(design(), a.q, a.n, a.output, JacobianWrt::angles, a.check); }
void frames_of(const BatchArgs& a) { frames_batch(design(), a.q, a.rear_pose, a.n, a.output, a.check); }
void points_of(const BatchArgs& a) { points_batch(design(), a.q, a.points, a.rear_pose, a.n, a.output, a.check); }
void lengths_of(const BatchArgs& a) {
    const auto& o = a.length_out;
    cylinder_lengths_batch(design(), a.q.theta_r, a.q.phi, a.q.theta_f, a.n, o[0], o[1], o[2], o[3], a.check);
}

// A batch entry point called on n neutral configurations with one change.
std::function<void()> batch(void (*entry)(const BatchArgs&), std::size_t n,
                            const std::function<void(BatchArgs&)>& change) {
    return [entry, n, change] {
        BatchArgs a(n);
        change(a);
        entry(a);
    };
}

// ---- the cases, by row id ----------------------------------------------------------------------------

// One entry per row of docs/errors.md: a table, however long, not a function to split.
// NOLINTNEXTLINE(readability-function-size)
const std::map<std::string, Case>& cases() {
    static const std::map<std::string, Case> registry = {
        {"C-1", [] { rot(Axis::x, nan); }},
        {"C-2", [] { rot(Axis::y, inf); }},
        {"C-3", cast<Axis>([](Axis a) { rot(a, 0.1); })},
        {"C-4",
         [] {
             const Eigen::Matrix4d T = rot(Axis::z, 1e300);
             CHECK(T.allFinite());
             const Eigen::Matrix3d R = T.block<3, 3>(0, 0);
             CHECK((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-15);
         }},
        {"C-5", [] { trans(0.0, -inf, 0.0); }},
        {"C-6", [] { T_0_1(with(RearPose(), &RearPose::theta1, nan)); }},
        {"C-7", [] { T_0_1(with(RearPose(), &RearPose::x1, inf)); }},
        {"C-8", on(ChainLengths{0.6, 0.1, 0.0, 0.6}, &ChainLengths::validate)},
        {"C-9", on(ChainLengths{-0.6, 0.1, 0.15, 0.6}, &ChainLengths::validate)},
        {"C-10", on(ChainLengths{0.6, 0.1, 0.15, inf}, &ChainLengths::validate)},
        {"C-11", on(q(0.0, 0.0, nan, 0.0), &JointAngles::validate)},
        {"C-12", [] { T_1_2(nan, 0.1); }},
        {"C-13", [] { T_1_2(-0.5, 0.0); }},
        {"C-14", [] { T_3_4(0.0, 0.1); }},
        {"C-15", [] { T_2_3(0.1, nan); }},
        {"C-16", [] { T_3_4(0.15, -inf); }},
        {"C-17", [] { T_4_5(inf, 0.0); }},
        {"C-18", [] { frames(design().chain(), q(0.0, 0.0, 0.0, nan)); }},
        {"C-19", [] { frames(with(design().chain(), &ChainLengths::l2, 0.0), JointAngles()); }},
        {"C-20", [] { forward(design().chain(), JointAngles(), with(RearPose(), &RearPose::phi1, inf)); }},
        {"C-21", [] { check_o5_at_phi_3(forward(design().chain(), q(0.0, 3.0, 0.0, 0.0)), design().chain()); }},
        {"C-22", [] { point_in_rear(design().chain(), JointAngles(), Eigen::Vector3d(0.0, 0.0, nan)); }},
        {"C-23",
         [] { point_in_rear(with(design().chain(), &ChainLengths::l4, -0.6), JointAngles(), Eigen::Vector3d::Zero()); }},
        {"C-24",
         [] {
             point_in_world(design().chain(), JointAngles(), Eigen::Vector3d::Zero(), with(RearPose(), &RearPose::z1, nan));
         }},
        {"C-25", [] { front_center(design().chain(), q(0.0, -inf, 0.0, 0.0)); }},
        {"C-26", [] { CylinderLinkage(nan, 1.0, 1.0); }},
        {"C-27", [] { CylinderLinkage(1.0, 0.1, inf); }},
        {"C-28", [] { CylinderLinkage(1.0, 3.0, 4.0); }},
        {"C-29", [] { CylinderLinkage(2.0, 1.0, 0.0); }},
        {"C-30", [] { CylinderLinkage::from_pins(Eigen::Vector2d(0.1, 0.0), Eigen::Vector2d(0.0, inf)); }},
        {"C-31", [] { CylinderLinkage::from_pins(Eigen::Vector2d(0.1, 0.0), Eigen::Vector2d(0.2, 0.0)); }},
        {"C-32", each({[] { design().linkage(Cylinder::rear_pitch).length(nan); },
                       [] { design().linkage(Cylinder::rear_pitch).length_squared(nan); }})},
        {"C-33", [] { design().linkage(Cylinder::front_pitch).moment_arm(inf); }},
        {"C-34",
         [] {
             // Both pins 1 m from the axis, a quarter turn apart: l² = 2 + 2 sin θ, zero at θ = −π/2.
             CylinderLinkage::from_pins(Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(0.0, 1.0))
                 .moment_arm(-asmkin_test::pi / 2);
         }},
        {"C-35", [] { design().linkage(Cylinder::steer_right).angle(nan); }},
        {"C-36", [] { design().linkage(Cylinder::steer_right).angle(-0.1); }},
        {"C-37", [] { design().linkage(Cylinder::steer_right).angle(10.0); }},
        {"C-38", on(CylinderSpec{0.0, 0.053}, &CylinderSpec::validate)},
        {"C-39", on(CylinderSpec{0.15, nan}, &CylinderSpec::validate)},
        {"C-40", on(CylinderSpec{0.15, 0.053, -0.04, 0.02}, &CylinderSpec::validate)},
        {"C-41", on(CylinderSpec{0.15, 0.053, 0.04, std::nullopt}, &CylinderSpec::validate)},
        {"C-42", on(CylinderSpec{0.15, 0.053, 0.04, 0.04}, &CylinderSpec::validate)},
        {"C-43", on(CylinderSpec::paper(), &CylinderSpec::piston_area)},
        {"C-44", on(CylinderSpec{0.15, 0.053, nan, 0.02}, &CylinderSpec::annulus_area)},
        {"C-45", on(CylinderSpec{0.15, 0.053, 0.04, 0.05}, &CylinderSpec::piston_area)},
        {"C-46", [] { CHECK_FALSE(CylinderSpec::paper().contains(nan)); }},
        {"C-47", on(SteerGeometry{0.2, 0.08, 0.0, 0.14}, &SteerGeometry::validate)},
        {"C-48", on(SteerGeometry{nan, 0.08, 0.02, 0.14}, &SteerGeometry::right_linkage)},
        {"C-49", on(SteerGeometry{0.2, 0.08, 0.02, -0.14}, &SteerGeometry::left_linkage)},
        {"C-50", on(RearPitchGeometry{0.086, 0.101, 0.175, 0.115, inf}, &RearPitchGeometry::validate)},
        {"C-51", on(RearPitchGeometry{0.086, 0.0, 0.175, 0.115, 0.081}, &RearPitchGeometry::linkage)},
        {"C-52", on(RearPitchGeometry{0.1, 0.1, 0.1, 0.1, 0.2}, &RearPitchGeometry::linkage)},
        {"C-53", on(FrontPitchGeometry{0.052, 0.031, nan}, &FrontPitchGeometry::validate)},
        {"C-54", on(FrontPitchGeometry{0.052, -0.031, 0.199}, &FrontPitchGeometry::linkage)},
        {"C-55", [] { CHECK_FALSE(design().joint_ranges().steer.contains(nan)); }},
        {"C-56", [] { joint_range({}, CylinderSpec::paper()); }},
        {"C-57",
         [] {
             // l² = k0 + kc cos θ + ks sin θ with l(0)² = k0 + kc = 0.01.
             joint_range({{Cylinder::front_pitch, CylinderLinkage(0.02, -0.01, 0.005)}}, CylinderSpec::paper());
         }},
        {"C-58",
         [] {
             joint_range({{Cylinder::front_pitch, design().linkage(Cylinder::front_pitch)}},
                         with(CylinderSpec::paper(), &CylinderSpec::stroke, -0.053));
         }},
        {"C-61", on(RollLimits{0.1, 0.5}, &RollLimits::validate)},
        {"C-62", on(RollLimits{-0.5, 4.0}, &RollLimits::validate)},
        {"C-63", on(RollLimits{0.0, 0.0}, &RollLimits::validate)},
        {"C-64", on(RollLimits{nan, 0.5}, &RollLimits::validate)},
        {"C-65", build([](Parts& p) { p.steer.ab = -0.204; })},
        {"C-66", build([](Parts& p) { p.chain.l2 = nan; })},
        {"C-67", build([](Parts& p) { p.cylinder.stroke = 0.0; })},
        {"C-68", build([](Parts& p) { p.cylinder.retracted_length = 0.3; })},
        {"C-69", build([](Parts& p) { p.steer = {1e200, 1e200, 1e200, 1e200}; })},
        {"C-70", build([](Parts& p) { p.roll = {-0.5, -0.1}; })},
        {"C-71", cast<Cylinder>([](Cylinder c) { design().linkage(c); })},
        {"C-72", [] { CHECK_FALSE(design().within_limits(q(nan, 0.0, 0.0, 0.0))); }},
        {"C-73", [] { design().require_within_limits(q(0.0, 0.9, 0.0, 0.0)); }},
        {"C-74", [] { design().require_within_limits(q(0.0, 0.0, nan, 0.0)); }},
        {"C-75", [] { design().require_within_limits(q(0.0, 0.0, 0.0, 1.0), "[17]"); }},
        {"C-76", [] { design().frames(q(1.0, 0.0, 0.0, 0.0)); }},
        {"C-77", cast<Limits>([](Limits c) { design().frames(q(1.0, 0.0, 0.0, 0.0), RearPose(), c); })},
        {"C-78", [] { design().forward(q(0.0, inf, 0.0, 0.0), RearPose(), Limits::ignore); }},
        {"C-79",
         [] {
             const Mechanism m = design();
             check_o5_at_phi_3(m.forward(q(0.0, 3.0, 0.0, 0.0), RearPose(), Limits::ignore), m.chain());
         }},
        {"C-80", cast<Limits>([](Limits c) { design().forward(JointAngles(), RearPose(), c); })},
        {"C-81", cast<Limits>([](Limits c) { design().front_center(JointAngles(), c); })},
        {"C-82", [] { design().front_center(q(0.0, 0.0, 0.7, 0.0)); }},
        {"C-83", [] { design().point_in_rear(JointAngles(), Eigen::Vector3d(nan, 0.0, 0.0)); }},
        {"C-84", cast<Limits>([](Limits c) { design().point_in_rear(JointAngles(), Eigen::Vector3d::Zero(), c); })},
        {"C-85",
         [] { design().point_in_world(JointAngles(), Eigen::Vector3d::Zero(), with(RearPose(), &RearPose::psi1, nan)); }},
        {"C-86",
         cast<Limits>([](Limits c) { design().point_in_world(JointAngles(), Eigen::Vector3d::Zero(), RearPose(), c); })},
        {"C-87", [] { design().cylinder_lengths(0.0, 0.0, -1.0); }},
        {"C-88", [] { design().cylinder_lengths(0.0, nan, 0.0, Limits::ignore); }},
        {"C-89", cast<Limits>([](Limits c) { design().cylinder_lengths(0.0, 0.0, 0.0, c); })},
        {"C-90", [] { design().joint_angle(Cylinder::front_pitch, nan); }},
        {"C-91", [] { CHECK(std::isnan(design().joint_angle(Cylinder::front_pitch, nan, Limits::nan))); }},
        {"C-92", [] { design().joint_angle(Cylinder::rear_pitch, 0.1); }},
        {"C-93", [] { design().joint_angle(Cylinder::rear_pitch, -inf, Limits::raise, "lengths[3]"); }},
        {"C-94",
         [] {
             // The steer range ends where the other steer cylinder is fully retracted (test_support.hpp), before BC
             // reaches full extension.
             design().joint_angle(Cylinder::steer_right, 0.203);
         }},
        {"C-95", cast<Limits>([](Limits p) { design().joint_angle(Cylinder::rear_pitch, 0.5, p); })},
        {"C-96", cast<Cylinder>([](Cylinder c) { design().joint_angle(c, 0.5, Limits::nan, "length"); })},
        {"C-300",
         [] {
             const Mechanism m = design();
             for (const double phi : {3.0, nan}) {
                 const JointAngles out = q(0.0, phi, 0.0, 0.0);
                 const Eigen::Vector3d p(0.1, 0.0, 0.0);
                 CHECK(m.forward(out, RearPose(), Limits::nan).array().isNaN().all());
                 for (const Eigen::Matrix4d& T : m.frames(out, RearPose(), Limits::nan)) CHECK(T.array().isNaN().all());
                 CHECK(m.front_center(out, Limits::nan).array().isNaN().all());
                 CHECK(m.point_in_rear(out, p, Limits::nan).array().isNaN().all());
                 CHECK(m.point_in_world(out, p, RearPose(), Limits::nan).array().isNaN().all());
             }
             const JointAngles in = q(0.01, 0.02, 0.03, 0.04);
             CHECK(m.forward(in, RearPose(), Limits::nan) == m.forward(in));
             CHECK(m.point_in_rear(in, Eigen::Vector3d(0.1, 0.0, 0.0), Limits::nan) ==
                   m.point_in_rear(in, Eigen::Vector3d(0.1, 0.0, 0.0)));
         }},
        {"C-301",
         [] {
             const Mechanism m = design();
             const CylinderLengths l = m.cylinder_lengths(0.01, 3.0, 0.02, Limits::nan);
             const CylinderLengths ref = m.cylinder_lengths(0.01, 0.0, 0.02);
             CHECK(std::isnan(l.steer_right));
             CHECK(std::isnan(l.steer_left));
             CHECK(l.rear_pitch == ref.rear_pitch);
             CHECK(l.front_pitch == ref.front_pitch);
         }},
        {"C-302",
         [] {
             // A cylinder whose linkage reaches past the stroke: a length between the two, outside the stroke.
             const Mechanism m = design();
             bool found = false;
             for (const Cylinder c : {Cylinder::steer_right, Cylinder::steer_left, Cylinder::rear_pitch,
                                      Cylinder::front_pitch}) {
                 const CylinderLinkage& L = m.linkage(c);
                 if (!(L.max_length() > m.cylinder().max_length())) continue;
                 found = true;
                 const double l = 0.5 * (L.max_length() + m.cylinder().max_length());
                 CHECK(std::isnan(m.joint_angle(c, l, Limits::nan)));
                 CHECK(std::abs(L.length(m.joint_angle(c, l, Limits::ignore)) - l) < 1e-12);
             }
             CHECK(found);
         }},
        {"C-303",
         [] {
             const Mechanism m = design();
             m.joint_angle(Cylinder::front_pitch, m.linkage(Cylinder::front_pitch).max_length() + 0.5, Limits::ignore);
         }},
        {"C-304",
         [] {
             design().point_in_world(q(0.0, 3.0, 0.0, 0.0), Eigen::Vector3d(nan, 0.0, 0.0), RearPose(), Limits::nan);
         }},
        {"C-305",
         [] {
             const Mechanism m = design();
             const std::size_t n = 130;  // three blocks of the kernels
             std::vector<double> tr(n), ph(n), ps(n), tf(n);
             for (std::size_t i = 0; i < n; ++i) {
                 tr[i] = 0.001 * static_cast<double>(i % 7), ph[i] = -0.002 * static_cast<double>(i % 5);
                 ps[i] = 0.003 * static_cast<double>(i % 3), tf[i] = 0.001 * static_cast<double>(i % 11);
             }
             std::vector<double> ref_T(16 * n), ref_F(80 * n), ref_P(3 * n);
             const JointArrays jq{tr.data(), ph.data(), ps.data(), tf.data()};
             forward_batch(m, jq, nullptr, n, ref_T.data());
             frames_batch(m, jq, nullptr, n, ref_F.data());
             points_batch(m, jq, nullptr, nullptr, n, ref_P.data());
             const std::vector<std::size_t> bad = {3, 64, 129};
             ph[3] = 3.0, tr[64] = nan, tf[129] = -inf;
             std::vector<double> T(16 * n), F(80 * n), P(3 * n);
             forward_batch(m, jq, nullptr, n, T.data(), Limits::nan);
             frames_batch(m, jq, nullptr, n, F.data(), Limits::nan);
             points_batch(m, jq, nullptr, nullptr, n, P.data(), Limits::nan);
             for (std::size_t i = 0; i < n; ++i) {
                 const bool masked = std::find(bad.begin(), bad.end(), i) != bad.end();
                 for (std::size_t k = 0; k < 16; ++k) {
                     CHECK((masked ? std::isnan(T[16 * i + k]) : T[16 * i + k] == ref_T[16 * i + k]));
                 }
                 for (std::size_t k = 0; k < 80; ++k) {
                     CHECK((masked ? std::isnan(F[80 * i + k]) : F[80 * i + k] == ref_F[80 * i + k]));
                 }
                 for (std::size_t k = 0; k < 3; ++k) {
                     CHECK((masked ? std::isnan(P[3 * i + k]) : P[3 * i + k] == ref_P[3 * i + k]));
                 }
             }
         }},
        {"C-306", batch(points_of, 2, [](BatchArgs& a) {
             a.phi[1] = 3.0;
             a.points = a.point_with(3, nan);
             a.check = Limits::nan;
         })},
        {"C-307",
         [] {
             BatchArgs a(2);
             a.theta_f[1] = -2.0;
             a.check = Limits::nan;
             lengths_of(a);
             CHECK(std::isnan(a.lengths[3][1]));
             CHECK(!std::isnan(a.lengths[3][0]));
             for (std::size_t k = 0; k < 3; ++k) CHECK(!std::isnan(a.lengths[k][1]));
         }},
        {"C-308", angles(Cylinder::rear_pitch, {0.17, 1.0}, Limits::ignore)},
        {"C-313", batch(jacobian_of, 3, [](BatchArgs& a) { a.theta_r[1] = nan; })},
        {"C-314", batch(jacobian_of, 1, [](BatchArgs& a) { a.phi[0] = 0.9; })},
        {"C-315", batch(jacobian_of, 2, [](BatchArgs& a) { a.output = nullptr; })},
        {"C-316", cast<JacobianWrt>([](JacobianWrt w) {
             const BatchArgs a(1);
             jacobian_batch(design(), a.q, a.n, a.output, w);
         })},
        {"C-317", cast<Limits>([](Limits c) { batch(jacobian_of, 1, [c](BatchArgs& a) { a.check = c; })(); })},
        {"C-318",
         [] {
             const double dead = design().linkage(Cylinder::steer_right).branch().hi;
             jacobian(design(), JointAngles{0.0, dead, 0.0, 0.0}, JacobianWrt::lengths, Limits::ignore);
         }},
        {"C-319",
         [] {
             BatchArgs a(3);
             a.phi[0] = 0.1, a.phi[1] = 0.9, a.theta_f[2] = nan;
             a.check = Limits::nan;
             jacobian_of(a);
             for (std::size_t e = 24; e < 72; ++e) CHECK(std::isnan(a.out[e]));
             const Jacobian J = jacobian(design(), JointAngles{0.0, 0.1, 0.0, 0.0});
             for (int r = 0; r < 6; ++r) {
                 for (int c = 0; c < 4; ++c) CHECK(a.out[4 * r + c] == J(r, c));
             }
             CHECK(std::isnan(jacobian(design(), JointAngles{0.0, 0.9, 0.0, 0.0}, JacobianWrt::angles,
                                       Limits::nan)(5, 3)));
         }},
        {"C-97", batch(forward_of, 3, [](BatchArgs& a) { a.theta_r[1] = nan; })},
        {"C-98", batch(forward_of, 1, [](BatchArgs& a) { a.phi[0] = 0.9; })},
        {"C-99", batch(forward_of, 200, [](BatchArgs& a) { a.theta_f[150] = nan; })},
        {"C-100", batch(forward_of, 2, [](BatchArgs& a) { a.rear_pose = a.pose_with(4, inf); })},
        {"C-101", batch(forward_of, 2, [](BatchArgs& a) { a.q.theta_r = nullptr; })},
        {"C-102", batch(forward_of, 2, [](BatchArgs& a) { a.output = nullptr; })},
        {"C-103", [] { CHECK_NOTHROW(forward_batch(design(), JointArrays(), nullptr, 0, nullptr)); }},
        {"C-104", [] {
             // psi = nullptr gives what psi all 0 gives.
             BatchArgs null_psi(2), zero_psi(2);
             null_psi.phi[0] = zero_psi.phi[0] = 0.3;
             null_psi.phi[1] = zero_psi.phi[1] = -0.2;
             null_psi.q.psi = nullptr;
             forward_of(null_psi);
             forward_of(zero_psi);
             CHECK(null_psi.out == zero_psi.out);
         }},
        {"C-105", cast<Limits>([](Limits c) { batch(forward_of, 1, [c](BatchArgs& a) { a.check = c; })(); })},
        {"C-106", batch(frames_of, 2, [](BatchArgs& a) { a.psi[1] = 0.7; })},
        {"C-107", batch(frames_of, 2, [](BatchArgs& a) { a.output = nullptr; })},
        {"C-108", cast<Limits>([](Limits c) { batch(frames_of, 1, [c](BatchArgs& a) { a.check = c; })(); })},
        {"C-109", batch(points_of, 2, [](BatchArgs& a) { a.points = a.point_with(5, nan); })},
        {"C-110", batch(points_of, 2, [](BatchArgs& a) { a.output = nullptr; })},
        {"C-111", batch(points_of, 2, [](BatchArgs& a) { a.q.phi = nullptr; })},
        {"C-112", batch(lengths_of, 3, [](BatchArgs& a) { a.phi[2] = -0.9; })},
        {"C-113", batch(lengths_of, 3, [](BatchArgs& a) { a.q.theta_f = nullptr; })},
        {"C-114", batch(lengths_of, 3, [](BatchArgs& a) { a.length_out[3] = nullptr; })},
        {"C-115", cast<Limits>([](Limits c) { batch(lengths_of, 1, [c](BatchArgs& a) { a.check = c; })(); })},
        {"C-116", angles(Cylinder::rear_pitch, {0.17, 0.3})},
        {"C-117",
         [] {
             const Mechanism m = design();
             const double l0 = m.linkage(Cylinder::rear_pitch).neutral_length();
             const std::vector<double> l = {nan, 0.3, l0};
             std::vector<double> out(3);
             joint_angle_batch(m, Cylinder::rear_pitch, l.data(), 3, out.data(), Limits::nan);
             CHECK(std::isnan(out[0]));
             CHECK(std::isnan(out[1]));
             CHECK(std::abs(out[2]) < 1e-12);  // the neutral length is at θr = 0
         }},
        {"C-118", cast<Limits>([](Limits p) { angles(Cylinder::rear_pitch, {0.3}, p)(); })},
        {"C-119", cast<Cylinder>([](Cylinder c) { angles(c, {0.17})(); })},
        {"C-120",
         [] {
             std::vector<double> out(1);
             joint_angle_batch(design(), Cylinder::rear_pitch, nullptr, 1, out.data());
         }},
        {"C-121", angles(Cylinder::rear_pitch, {0.3}, Limits::raise, nullptr)},
        {"C-122", [] { steer_angle(design().linkage(Cylinder::steer_left).length(0.1))(); }},
        {"C-123", steer_angle(nan)},
        {"C-124",
         [] {
             const std::vector<double> l = {0.17};
             steer_angle_batch(design(), l.data(), l.data(), 1, nullptr);
         }},
        {"C-127", cast<Mode>([](Mode mode) { Articulation(design(), mode); })},
        {"C-128", cast<Mode>([](Mode mode) { Articulation(design()).set_mode(mode); })},
        {"C-129", [] { Articulation(design(), Mode::active).command(Command()); }},
        {"C-130", [] { Articulation(design()).command(with(Command(), &Command::phi, 0.1)); }},
        {"C-131", [] { Articulation(design(), Mode::active).command(with(Command(), &Command::phi, nan)); }},
        {"C-132", [] { Articulation(design(), Mode::active).command(with(Command(), &Command::theta_f, inf)); }},
        {"C-133", [] { Articulation(design(), Mode::active).command(with(Command(), &Command::phi, 1.0)); }},
        {"C-134", [] { Articulation(design(), Mode::active).command(with(Command(), &Command::rear_pitch, 0.3)); }},
        {"C-135",
         [] {
             const Mechanism m = design();
             Command c;
             c.phi = 0.1;
             c.steer_right = m.linkage(Cylinder::steer_right).length(0.2);
             Articulation(m, Mode::active).command(c);
         }},
        {"C-136", [] { Articulation(design(), Mode::float_).impose(ImposedMotion()); }},
        {"C-137", [] { Articulation(design()).impose(with(ImposedMotion(), &ImposedMotion::phi, 0.1)); }},
        {"C-138", [] { Articulation(design()).impose(with(ImposedMotion(), &ImposedMotion::psi, nan)); }},
        {"C-139",
         [] {
             const Mechanism m = design();
             Articulation a(m, Mode::float_);
             const MotionResult r = a.impose(with(ImposedMotion(), &ImposedMotion::theta_r, 2.0));
             REQUIRE(r.stops.size() == 1);
             CHECK(r.stops[0].joint == Joint::rear_pitch);
             CHECK(r.stops[0].end == RangeEnd::hi);
             CHECK(r.stops[0].requested == 2.0);
             CHECK(r.joints.theta_r == m.joint_ranges().rear_pitch.hi);
         }},
        {"C-140",
         [] {
             Articulation a(design());
             const MotionResult r = a.impose(with(ImposedMotion(), &ImposedMotion::psi, -10.0));
             REQUIRE(r.stops.size() == 1);
             CHECK(r.joints.psi == -0.5);
             CHECK_FALSE(r.stops[0].limit.has_value());
         }},
        {"C-141",
         cast<PitchPolicy>(
             [](PitchPolicy p) { with(OrientationIKOptions(), &OrientationIKOptions::policy, p).validate(); })},
        {"C-142", on(with(OrientationIKOptions(), &OrientationIKOptions::tolerance, 0.0), &OrientationIKOptions::validate)},
        {"C-143", on(with(OrientationIKOptions(), &OrientationIKOptions::tolerance, nan), &OrientationIKOptions::validate)},
        {"C-144", on(with(OrientationIKOptions(), &OrientationIKOptions::theta_r, inf), &OrientationIKOptions::validate)},
        {"C-145",
         cast<Unreachable>(
             [](Unreachable u) { with(OrientationIKOptions(), &OrientationIKOptions::on_unreachable, u).validate(); })},
        {"C-146", on(with(PositionIKOptions(), &PositionIKOptions::tolerance, 0.5), &PositionIKOptions::validate)},
        {"C-147",
         cast<Unreachable>(
             [](Unreachable u) { with(PositionIKOptions(), &PositionIKOptions::on_unreachable, u).validate(); })},
        {"C-148", [] { orientation_from_ypr(0.0, nan, 0.0); }},
        {"C-320",
         [] {
             std::vector<double> R(27, 0.0);
             for (std::size_t i = 0; i < 3; ++i) R[9 * i] = R[9 * i + 4] = R[9 * i + 8] = 1.0;
             R[9 + 8] = -1.0;  // diag(1, 1, -1)
             std::vector<IKSolution> out(3);
             orientation_ik_batch(design(), R.data(), 3, {}, out.data());
         }},
        {"C-321",
         [] {
             // Row-major rotations: the identity, then twice a yaw of π/2 (past the steer range).
             const std::vector<double> R{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, -1, 0, 1, 0, 0, 0, 0, 1, 0, -1, 0, 1, 0, 0, 0, 0, 1};
             std::vector<IKSolution> out(3);
             orientation_ik_batch(design(), R.data(), 3, {}, out.data(), nullptr, 2);
         }},
        {"C-322",
         [] {
             const double x = front_center(design().chain(), JointAngles{}).x();  // O5 at neutral: reached
             const std::vector<double> p{x, 0.0, 0.0, nan, 0.0, 0.0};
             std::vector<IKSolution> out(2);
             position_ik_batch(design(), p.data(), 2, {}, out.data());
         }},
        {"C-323",
         each({[] {
                   std::vector<IKSolution> out(2);
                   orientation_ik_batch(design(), nullptr, 2, {}, out.data());
               },
               [] {
                   const std::vector<double> R(18, 0.0);
                   orientation_ik_batch(design(), R.data(), 2, {}, nullptr);
               },
               [] {
                   std::vector<IKSolution> out(2);
                   position_ik_batch(design(), nullptr, 2, {}, out.data());
               },
               [] {
                   const std::vector<double> p(6, 0.0);
                   position_ik_batch(design(), p.data(), 2, {}, nullptr);
               }})},
        {"C-324",
         each({[] {
                   const std::vector<double> R{1, 0, 0, 0, 1, 0, 0, 0, 1};
                   std::vector<IKSolution> out(1);
                   orientation_ik_batch(design(), R.data(), 1, {}, out.data(), nullptr, 1025);
               },
               [] {
                   const std::vector<double> p{1.45, 0.0, 0.0};
                   std::vector<IKSolution> out(1);
                   position_ik_batch(design(), p.data(), 1, {}, out.data(), 1025);
               }})},
        {"C-149",
         [] {
             Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
             R(1, 2) = nan;
             orientation_ik(design(), R);
         }},
        {"C-150", [] { orientation_ik(design(), 2.0 * Eigen::Matrix3d::Identity()); }},
        {"C-151", [] { orientation_ik(design(), Eigen::Vector3d(1.0, 1.0, -1.0).asDiagonal().toDenseMatrix()); }},
        {"C-152",
         [] {
             OrientationIKOptions o;
             o.policy = PitchPolicy::fixed_rear;
             o.theta_r = 1.0;
             orientation_ik(design(), Eigen::Matrix3d::Identity(), o);
         }},
        {"C-153",
         cast<PitchPolicy>([](PitchPolicy p) {
             orientation_ik(design(), Eigen::Matrix3d::Identity(), with(OrientationIKOptions(), &OrientationIKOptions::policy, p));
         })},
        {"C-154", [] { orientation_ik(design(), orientation_from_ypr(asmkin_test::pi / 2, 0.0, 0.0)); }},
        {"C-155",
         [] {
             const Mechanism m = design();
             const Eigen::Matrix3d past_the_steer_range = orientation_from_ypr(asmkin_test::pi / 2, 0.0, 0.0);
             const IKSolution s = orientation_ik(m, past_the_steer_range, nearest_orientation);
             CHECK_FALSE(s.reachable);
             CHECK(s.residual > 0.1);
             CHECK(m.within_limits(s.joints));
         }},
        {"C-156", [] { position_ik(design(), Eigen::Vector3d(nan, 0.0, 0.0)); }},
        {"C-157", [] { position_ik(design(), Eigen::Vector3d(1e6, 0.0, 0.0)); }},
        {"C-158",
         [] {
             const Mechanism m = design();
             const IKSolution s = position_ik(m, Eigen::Vector3d(1e300, 0.0, 0.0), nearest_position);
             CHECK_FALSE(s.reachable);
             CHECK(m.within_limits(s.joints));
         }},
        {"C-159",
         [] {
             position_ik(design(), Eigen::Vector3d(1.0, 0.0, 0.0), with(PositionIKOptions(), &PositionIKOptions::tolerance, -1.0));
         }},
        {"C-165", each_paper_function([](Parts& p) { p.steer.ab = 0.0; }, 0.0)},
        {"C-166", each_paper_function([](Parts& p) { p.rear.cd = nan; }, 0.0)},
        {"C-167", each_paper_function([](Parts& p) { p.front.ab = -0.052; }, 0.0)},
        {"C-169", [] { with_pin_dimensions(design(), pins_with(PinDimension::steer_ab, 0.0)); }},
        {"C-170", [] { with_pin_dimensions(design(), pins_with(PinDimension::rear_pitch_af, nan)); }},
        {"C-171", [] { range_sensitivity(design())(3, 0, PinDimension::steer_ab); }},
        {"C-172", [] { range_sensitivity(design())(0, 2, PinDimension::steer_ab); }},
        {"C-173", cast<PinDimension>([](PinDimension d) { range_sensitivity(design())(0, 0, d); })},
        {"C-176", cast<Distribution>([](Distribution d) { DimensionTolerance{0.001, d}.standard_deviation(); })},
        {"C-177", on(with(DimensionTolerance(), &DimensionTolerance::tolerance, nan), &DimensionTolerance::standard_deviation)},
        {"C-178", [] { perturbed_pin_dimensions(pin_dimensions(design()), tolerance_of(PinDimension::steer_ab, -0.001), 1, 0); }},
        {"C-179", [] { perturbed_pin_dimensions(pin_dimensions(design()), tolerance_of(PinDimension::front_pitch_bc, 0.031), 1, 0); }},
        {"C-180", cast<Distribution>([](Distribution d) {
             perturbed_pin_dimensions(pin_dimensions(design()), tolerance_of(PinDimension::front_pitch_ad, 0.0, d), 1, 0);
         })},
        {"C-181", [] { perturbed_pin_dimensions(pins_with(PinDimension::steer_ab, nan), PinTolerances(), 1, 0); }},
        {"C-182", [] {
             const PinDimensions nominal = pin_dimensions(design());
             const PinTolerances t = tolerance_of(PinDimension::steer_ab, 0.001);
             const PinDimensions d = perturbed_pin_dimensions(nominal, t, 7, std::numeric_limits<std::size_t>::max());
             CHECK(std::abs(d[0] - nominal[0]) <= 0.001);
             CHECK(d[1] == nominal[1]);
         }},
        {"C-183", [] { monte_carlo_ranges(design(), PinTolerances{}, 0, 1); }},
        {"C-184", [] { monte_carlo_ranges(design(), PinTolerances{}, 10000001, 1); }},
        {"C-185", [] { monte_carlo_ranges(design(), PinTolerances{}, 10, 1, 1025); }},
        {"C-186", [] { monte_carlo_ranges(design(), tolerance_of(PinDimension::rear_pitch_de, inf), 10, 1); }},
        {"C-188", cast<Cylinder>([](Cylinder c) { joint_of(c); })},
        {"C-189", cast<Joint>([](Joint j) { cylinders_of(j); })},
        {"C-190", cast<Cylinder>([](Cylinder c) { cylinder_count(c); })},
        {"C-191", cast<Joint>([](Joint j) { joint_limits(design(), j); })},
        {"C-192", [] { check_joint_angle(design(), Joint::steer, 1.0, "angle"); }},
        {"C-193", [] { check_joint_angle(design(), Joint::roll, nan, "psi"); }},
        {"C-194", cast<Joint>([](Joint j) { check_joint_angle(design(), j, 0.0, "angle"); })},
        {"C-195", [] { displaced_volume(spec_d, nan); }},
        {"C-196", [] { displaced_volume(CylinderSpec::paper(), 0.01); }},
        {"C-197",
         [] {
             const CylinderLengths from{0.17, 0.17, 0.17, 0.17};
             displaced_volumes(spec_d, from, with(from, &CylinderLengths::front_pitch, inf));
         }},
        {"C-198", [] { cylinder_speed(design(), Cylinder::rear_pitch, 1.0, 0.1); }},
        {"C-199", [] { cylinder_speed(design(), Cylinder::rear_pitch, 0.0, nan); }},
        {"C-200", cast<Limits>([](Limits c) { cylinder_speed(design(), Cylinder::rear_pitch, 1.0, 0.1, c); })},
        {"C-309",
         [] {
             const Mechanism m = design();
             for (const double a : {3.0, nan}) {
                 CHECK(std::isnan(cylinder_speed(m, Cylinder::rear_pitch, a, 0.1, Limits::nan)));
                 CHECK(std::isnan(joint_rate(m, Cylinder::front_pitch, a, 0.1, Limits::nan)));
                 CHECK(std::isnan(joint_torque(m, Cylinder::steer_left, a, 10.0, Limits::nan)));
                 CHECK(std::isnan(steer_torque(m, a, 10.0, -10.0, Limits::nan)));
                 CHECK(std::isnan(pressure_torque(m, Joint::rear_pitch, a, 1e5, 1, Limits::nan)));
             }
             CHECK(cylinder_speed(m, Cylinder::rear_pitch, 0.01, 0.1, Limits::nan) ==
                   cylinder_speed(m, Cylinder::rear_pitch, 0.01, 0.1));
         }},
        {"C-310", [] { cylinder_speed(design(), Cylinder::rear_pitch, 3.0, nan, Limits::nan); }},
        {"C-201", cast<Cylinder>([](Cylinder c) { cylinder_speed(design(), c, 0.0, 0.1); })},
        {"C-202",
         [] {
             const Mechanism m = design();
             joint_rate(m, Cylinder::front_pitch, m.linkage(Cylinder::front_pitch).max_length_angle(), 0.01,
                        Limits::ignore);
         }},
        {"C-203", [] { joint_rate(design(), Cylinder::front_pitch, 0.0, inf); }},
        {"C-204", [] { cylinder_force(spec_d, nan, 0.0); }},
        {"C-205", [] { cylinder_force(CylinderSpec::paper(), 1e6, 0.0); }},
        {"C-206", [] { joint_torque(design(), Cylinder::rear_pitch, 0.0, -inf); }},
        {"C-207", [] { joint_torque(design(), Cylinder::rear_pitch, nan, 1000.0, Limits::ignore); }},
        {"C-208", [] { steer_torque(design(), 0.0, 1000.0, nan); }},
        {"C-209", [] { steer_torque(design(), 0.9, 1000.0, 1000.0); }},
        {"C-210", [] { pressure_torque(with_diameters(), Joint::roll, 0.0, 1e6, 1); }},
        {"C-211", [] { pressure_torque(with_diameters(), Joint::steer, 0.0, 1e6, 0); }},
        {"C-212", [] { pressure_torque(with_diameters(), Joint::steer, 0.0, -1.0, 1); }},
        {"C-213", [] { pressure_torque(with_diameters(), Joint::steer, 0.0, nan, 1); }},
        {"C-214", cast<Joint>([](Joint j) { pressure_torque(with_diameters(), j, 0.0, 1e6, 1); })},
        {"C-215", [] { pressure_torque(design(), Joint::front_pitch, 0.0, 1e6, -1); }},
        {"C-216", [] { turning_radius(design(), nan); }},
        {"C-217", [] { turning_radius(design(), 1.0); }},
        {"C-218", [] { turning_radius(design(), 2.0, Limits::ignore); }},
        {"C-219", cast<Limits>([](Limits c) { turning_radius(design(), 1.0, c); })},
        {"C-220",
         [] {
             const TurningRadius r = turning_radius(design(), 0.0);
             CHECK(r.rear == inf);
             CHECK(r.front == inf);
         }},
        {"C-221", path({0.0}, {0.0}, {1.0})},
        {"C-222", path({}, {}, {1.0})},
        {"C-223", path({0.0, 1.0, 1.0}, {0.0, 0.0, 0.0}, {1.0})},
        {"C-224", path({0.0, nan}, {0.0, 0.0}, {1.0})},
        {"C-225", path({0.0, 1.0, 2.0}, {0.0, 0.0}, {1.0})},
        {"C-226", path({0.0, 1.0}, {0.0, 0.9}, {1.0})},
        {"C-227", path({0.0, 1.0, 2.0}, {0.0, 0.0, 0.0}, {1.0, 1.0})},
        {"C-228", path({0.0, 1.0}, {0.0, 0.0}, {nan})},
        {"C-229", path({0.0, 1.0}, {0.0, 0.0}, {1.0}, with(PlanarPose(), &PlanarPose::heading, inf))},
        {"C-230", path({0.0, 1.0}, {0.0, 0.0}, {1.0}, PlanarPose(), 0)},
        {"C-231", path({0.0, 1.0}, {0.0, 0.0}, {1.0}, PlanarPose(), -3)},
        {"C-232",
         [] {
             const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(20001, 0.0, 1.0);
             articulated_path(design(), t, Eigen::VectorXd::Zero(20001), vec({1.0}), PlanarPose{}, 10000);
         }},
        {"C-233", path({0.0, 10.0}, {0.0, 0.0}, {1e308})},
        {"C-234",
         cast<Limits>([](Limits c) { path({0.0, 1.0}, {0.0, 0.0}, {1.0}, PlanarPose(), 10, c)(); })},
        {"C-311",
         [] {
             for (const double phi : {1.0, nan}) {
                 const TurningRadius r = turning_radius(design(), phi, Limits::nan);
                 CHECK(std::isnan(r.rear));
                 CHECK(std::isnan(r.front));
             }
         }},
        {"C-312", [] { path({0.0, 1.0}, {0.0, 0.0}, {1.0}, PlanarPose(), 10, Limits::nan)(); }},
        {"C-235", [] { nose_rise(design(), 1); }},
        {"C-236", [] { nose_rise(design(), -5); }},
        {"C-237", [] { nose_rise(design(), 2000000); }},
        {"C-238", [] { nose_rise(design(), 11, Eigen::Vector3d(0.6, nan, 0.0)); }},
        {"C-239", [] { nose_rise(design(), 11, Eigen::Vector3d(0.6, 0.0, 0.0), 1.0); }},
        {"C-240", [] { nose_rise(design(), 11, Eigen::Vector3d(0.6, 0.0, 0.0), 0.0, 0.0, nan); }},
        {"C-241", on(grid(0, 3, 3), &WorkspaceGrid::size)},
        {"C-242", on(grid(3, 3, 16777217), &WorkspaceGrid::size)},
        {"C-243", on(grid(16777216, 16777216, 16777216, 16777216), &WorkspaceGrid::size)},
        {"C-244", cast<Sampling>([](Sampling s) { workspace_axes(design(), with(grid(3, 3, 3), &WorkspaceGrid::by, s)); })},
        {"C-245", [] { workspace_axes(design(), rolled(0.2, 0.1)); }},
        {"C-246", [] { workspace_axes(design(), rolled(nan, 0.1)); }},
        {"C-247", [] { workspace_axes(design(), rolled(-1.0, 0.0)); }},
        {"C-248",
         [] {
             CHECK(workspace_bytes(std::numeric_limits<std::size_t>::max(), true, true) ==
                   std::numeric_limits<std::size_t>::max());
         }},
        {"C-249", [] { check_workspace_memory(std::size_t{1000000000} * 1000000000); }},
        {"C-250", [] { workspace(design(), grid(3, 3, 3), nullptr, nullptr, nullptr); }},
        {"C-251", [] { workspace_3x3x3(grid(3, 3, 3), 2000); }},
        {"C-252", [] { workspace_3x3x3(grid(3, 3, 3, 0)); }},
        {"C-253", [] { workspace_3x3x3(grid(3, 3, 3), 1, [](double) { return false; }); }},
        {"C-254",
         [] {
             const Progress throws = [](double) -> bool { throw std::runtime_error("from the callback"); };
             workspace_3x3x3(grid(3, 3, 3), 1, throws);
         }},
        {"C-255", [] { workspace_bounds(design(), grid(16777216, 16777216, 16777216)); }},
        {"C-256", [] { workspace_bounds(design(), grid(3, 3, 3), 1025); }},
        {"C-257", [] { workspace_voxels(design(), grid(3, 3, 3), 0.0); }},
        {"C-258", [] { workspace_voxels(design(), grid(3, 3, 3), nan); }},
        {"C-259", [] { workspace_voxels(design(), grid(3, 3, 3), 1e-9); }},
        {"C-260",
         [] {
             const WorkspaceVoxels v = workspace_voxels(design(), grid(3, 3, 3), 1e300);
             CHECK(v.shape == std::array<std::size_t, 3>{1, 1, 1});
             CHECK(v.occupied(0, 0, 0));
         }},
        {"C-261",
         [] {
             const WorkspaceVoxels v = workspace_voxels(design(), grid(3, 3, 3), 1e300);
             CHECK_FALSE(v.occupied(1, 0, 0));
             CHECK_FALSE(v.occupied(0, std::numeric_limits<std::size_t>::max(), 0));
         }},
        {"C-262", [] { CylinderLinkage(2.0, -1.0, 1e-16); }},
        {"C-263", [] { CylinderLinkage(1.7e308, 1e308, 1e308); }},
        {"C-264", on(ChainLengths{0.6, 1e308, 0.15, 0.6}, &ChainLengths::validate)},
        {"C-265", [] { point_in_rear(design().chain(), JointAngles(), Eigen::Vector3d(1e301, 0.0, 0.0)); }},
        {"C-266", [] { T_0_1(with(RearPose(), &RearPose::y1, -1e301)); }},
        {"C-267", batch(forward_of, 2, [](BatchArgs& a) { a.rear_pose = a.pose_with(6, 1e301); })},
        {"C-268", batch(points_of, 2, [](BatchArgs& a) { a.points = a.point_with(1, 1e308); })},
        {"C-269", [] { position_ik(design(), Eigen::Vector3d(0.0, 0.0, 1e301)); }},
        {"C-270",
         [] {
             const IKSolution s = position_ik(design(), Eigen::Vector3d(1e200, 0.0, 0.0), nearest_position);
             // Along +x the neutral O5 = (l1 + l2 + l3 + l4, 0, 0) is the nearest point.
             CHECK(std::abs(s.joints.theta_r) <= 1e-6);
             CHECK(std::abs(s.joints.phi) <= 1e-6);
             CHECK(std::abs(s.joints.theta_f) <= 1e-6);
             CHECK(asmkin_test::close_rel(s.residual, 1e200, 1e-15));
             CHECK_FALSE(s.reachable);
         }},
        {"C-271",
         [] {
             const TurningRadius left = turning_radius(design(), 5e-324);
             CHECK(left.rear == inf);
             CHECK(left.front == inf);
             const TurningRadius right = turning_radius(design(), -5e-324);
             CHECK(right.rear == -inf);
             CHECK(right.front == -inf);
         }},
        {"C-272", each_paper_function([](Parts&) {}, 1e200)},
        {"C-273",
         [] {
             const WorkspaceVoxels v = workspace_voxels(design(), grid(3, 3, 3), 7.2e280);
             CHECK(v.shape == std::array<std::size_t, 3>{1, 1, 1});
             CHECK(v.occupied(0, 0, 0));
             CHECK(v.occupied_volume() == inf);
         }},
        {"C-274",
         [] {
             const WorkspaceVoxels v = workspace_voxels(design(), grid(1, 1, 1), 1e-314);
             CHECK(v.shape == std::array<std::size_t, 3>{1, 1, 1});
             CHECK(v.occupied(0, 0, 0));
         }},
        {"C-275", [] { joint_rate(design(), Cylinder::front_pitch, 0.0, 1e308); }},
        {"C-276",
         [] {
             displaced_volumes(with_diameters().cylinder(), CylinderLengths{0.16, 0.16, 0.16, -1e308},
                               CylinderLengths{0.16, 0.16, 0.16, 1e308});
         }},
        {"C-277", [] { displaced_volume(CylinderSpec{2.5, 0.053, 2.0, 1.0}, 1e308); }},
        {"C-278", [] { set_num_threads(1025); }},
        {"C-279", [] { joint_label(static_cast<Joint>(4)); }},
        {"C-280", [] { angle_symbol(static_cast<Joint>(4)); }},
        {"C-290", [] { batch_ranges(design(), pin_dimensions(design()).data(), 0); }},
        {"C-291",
         [] {
             const std::vector<double> d = two_designs(PinDimension::steer_gf, inf);
             batch_ranges(design(), d.data(), 2, InvalidDesign::return_nan);
         }},
        {"C-292",
         [] {
             const std::vector<double> d = two_designs(PinDimension::rear_pitch_ab, -0.01);
             batch_ranges(design(), d.data(), 2);
         }},
        {"C-293",
         [] {
             const std::vector<double> d = two_designs(PinDimension::rear_pitch_ab, -0.01);
             const DesignRanges r = batch_ranges(design(), d.data(), 2, InvalidDesign::return_nan);
             const JointRanges nominal = design().joint_ranges();
             CHECK(r.valid(0));
             CHECK_FALSE(r.valid(1));
             CHECK(r.rear_pitch.status[1] == SampleStatus::nonpositive_dimension);
             CHECK(std::isnan(r.rear_pitch.lo[1]));
             CHECK(std::isnan(r.rear_pitch.hi[1]));
             CHECK_FALSE(r.rear_pitch.lo_limit[1].has_value());
             CHECK(r.rear_pitch.lo[0] == nominal.rear_pitch.lo);
             CHECK(r.steer.hi[1] == nominal.steer.hi);
             CHECK(r.front_pitch.lo[1] == nominal.front_pitch.lo);
             CHECK(r.front_pitch.hi_limit[1] == nominal.front_pitch.hi_limit);
         }},
        {"C-294", [] { batch_ranges(design(), pin_dimensions(design()).data(), 1, InvalidDesign::raise, 1025); }},
        {"C-295",
         [] { batch_ranges(design(), pin_dimensions(design()).data(), 1, static_cast<InvalidDesign>(2)); }},
        {"C-297", on(CylinderSpec{0.2, 0.08, 40.0, 20.0}, &CylinderSpec::validate)},
        {"C-298", each({[] { design().require_within_limits(q(0.0, 30.0, 0.0, 0.0)); },
                        [] { design().frames(q(0.0, 30.0, 0.0, 0.0)); },
                        [] { check_joint_angle(design(), Joint::steer, 30.0, "phi"); },
                        [] { turning_radius(design(), 30.0); }})},
        {"C-296",
         [] {
             const std::vector<double> d = two_designs(PinDimension::steer_ab, 0.1);
             batch_ranges(design(), d.data(), 2).valid(2);
         }},
    };
    return registry;
}

// The families whose case reads all it needs from the row, so that their rows need no case of their own:
// to_string of an enum value, and the paper's functions on a non-finite argument.
const std::vector<std::pair<std::function<bool(const Row&)>, Case>> families = {
    {[](const Row& row) { return row.entry == "`to_string`"; }, to_string_of_cast},
    {[](const Row& row) {
         return row.entry.rfind("`paper::", 0) == 0 && asmkin_test::contains(row.input, "NaN or ±inf");
     },
     each_paper_function_non_finite},
};

// The cases that take the row: its own, by id, and the families'. Exactly one must.
std::vector<const Case*> cases_of(const Row& row) {
    std::vector<const Case*> out;
    if (const auto it = cases().find(row.id); it != cases().end()) out.push_back(&it->second);
    for (const auto& [takes, family] : families)
        if (takes(row)) out.push_back(&family);
    return out;
}

// The names an outcome column may give, by the exception's dynamic type.
std::string type_name(const std::exception& e) {
    static const std::map<std::type_index, std::string> names = {
        {typeid(std::invalid_argument), "std::invalid_argument"},
        {typeid(std::domain_error), "std::domain_error"},
        {typeid(std::out_of_range), "std::out_of_range"},
        {typeid(std::length_error), "std::length_error"},
        {typeid(std::overflow_error), "std::overflow_error"},
        {typeid(std::logic_error), "std::logic_error"},
        {typeid(std::runtime_error), "std::runtime_error"},
        {typeid(ModeError), "asmkin::ModeError"},
        {typeid(UnreachableError), "asmkin::UnreachableError"},
        {typeid(WorkspaceTooLarge), "asmkin::WorkspaceTooLarge"},
        {typeid(WorkspaceCancelled), "asmkin::WorkspaceCancelled"},
    };
    const auto it = names.find(typeid(e));
    return it == names.end() ? std::string("unlisted type ") + typeid(e).name() : it->second;
}

void check_row(const Row& row, const Case& c) {
    static const std::regex raises(R"re(^raises ([A-Za-z_:]+): "(.+)"$)re");
    const std::vector<Call> calls = c.calls(row);
    REQUIRE_FALSE(calls.empty());
    std::smatch m;
    if (std::regex_match(row.outcome, m, raises)) {
        const std::string type = m[1];
        CHECK(std::any_of(calls.begin(), calls.end(), [](const Call& call) { return !call.fragment; }));
        for (const Call& call : calls) {
            const std::string fragment = call.fragment.value_or(m[2]);
            try {
                call.run();
            } catch (const std::exception& e) {
                INFO("what(): " << e.what());
                CHECK(type_name(e) == type);
                CHECK(asmkin_test::contains(e.what(), fragment));
                continue;
            }
            FAIL_CHECK("no exception; the row expects " << type << " containing \"" << fragment << "\"");
        }
    } else if (row.outcome.rfind("converted: ", 0) == 0) {
        for (const Call& call : calls) call.run();  // the case CHECKs the conversion; any exception fails the row
    } else {
        FAIL("outcome column neither `raises <Type>: \"<fragment>\"` nor `converted: ...`: " << row.outcome);
    }
}

// ---- the public entry points of the headers ----------------------------------------------------------
//
// A line-based parse of cpp/include/asmkin/*.hpp (not detail/), enough for this code base's one-declaration-
// a-line style: `//` comments are dropped; a stack follows the braces, recording for each `{` whether it
// opens a namespace, a class or struct (public part only: `private:` up to `public:` is skipped), an enum
// or anything else (a function body, an initialiser). At namespace or class scope, a line that starts
// with an optional `static`/`explicit`/`inline`, an optional type and then `name(` declares the
// function, constructor or member `name`; `operator()` is taken, the comparison operators are not (they
// take no bad input). Names are qualified by the enclosing classes and by the namespaces inside asmkin:
// `Mechanism::joint_angle`, `paper::corrected::eq27_alpha2`. Overloads share a name, so one row for a
// name satisfies all its overloads (the table still lists each overload's own inputs).
std::set<std::string> public_entry_points() {
    static const std::regex namespace_open(R"(^\s*namespace\s+([\w:]+)\s*\{)");
    static const std::regex class_open(R"(^\s*(?:class|struct)\s+(\w+)\b[^;]*\{)");
    static const std::regex enum_open(R"(^\s*enum\b)");
    static const std::regex access(R"(^\s*(public|private|protected)\s*:)");
    static const std::regex declaration(
        R"(^\s*(?:(?:static|explicit|inline|constexpr|virtual)\s+)*(?:(?:const\s+)?[\w:<>,]+(?:<[^()]*>)?[\s*&]+)?(operator\(\)|\w+)\s*\()");
    static const std::set<std::string> keywords = {"if", "for", "while", "switch", "return", "sizeof", "throw"};
    struct Scope {
        enum Kind { ns, cls, other } kind;
        std::string name;
        bool is_public;
    };
    std::set<std::string> names;
    const std::filesystem::path dir = std::filesystem::path(ASMKIN_SOURCE_DIR) / "cpp" / "include" / "asmkin";
    for (const auto& file : std::filesystem::directory_iterator(dir)) {
        if (!file.is_regular_file() || file.path().extension() != ".hpp") continue;  // skips detail/
        std::istringstream text(read_text(file.path()));
        std::vector<Scope> stack;
        for (std::string line; std::getline(text, line);) {
            if (const auto c = line.find("//"); c != std::string::npos) line.erase(c);
            std::smatch m;
            const bool at_decl_scope = stack.empty() || stack.back().kind == Scope::ns ||
                                       (stack.back().kind == Scope::cls && stack.back().is_public);
            if (!stack.empty() && stack.back().kind == Scope::cls && std::regex_search(line, m, access)) {
                stack.back().is_public = m[1] == "public";
                continue;
            }
            std::optional<Scope> opens;
            if (std::regex_search(line, m, namespace_open)) {
                opens = Scope{Scope::ns, m[1], true};
            } else if (std::regex_search(line, m, class_open)) {
                opens = Scope{Scope::cls, m[1], line.find("struct") != std::string::npos};  // class: private first
            } else if (std::regex_search(line, enum_open)) {
                opens = Scope{Scope::other, "", false};
            } else if (at_decl_scope && std::regex_search(line, m, declaration) && !keywords.count(m[1])) {
                std::string qualified;
                for (const Scope& s : stack) {
                    if (s.kind == Scope::cls || (s.kind == Scope::ns && s.name != "asmkin")) {
                        std::string n = s.name;
                        if (n.rfind("asmkin::", 0) == 0) n.erase(0, 8);
                        qualified += n + "::";
                    }
                }
                names.insert(qualified + std::string(m[1]));
            }
            for (char ch : line) {
                if (ch == '{') {
                    stack.push_back(opens ? *opens : Scope{Scope::other, "", false});
                    opens.reset();
                } else if (ch == '}' && !stack.empty()) {
                    stack.pop_back();
                }
            }
        }
    }
    return names;
}

// The entry points named in the rows' entry-point column: every `name` or `Class::name(...)` in backticks.
std::set<std::string> covered_entry_points() {
    static const std::regex name(R"(^((?:\w+::)*(?:operator\(\)|~?\w+)))");
    std::set<std::string> out;
    for (const Row& row : rows()) {
        for (const std::string& text : row_entry_points(row)) {
            std::smatch m;
            if (std::regex_search(text, m, name)) out.insert(m[1]);
        }
    }
    return out;
}

// Public names that take no input that could be bad: accessors of validated objects, the constructors of
// the exception types (built by the library), and calls on a Mechanism alone (valid by construction).
const std::set<std::string> no_input = [] {
    const std::map<std::string, std::vector<std::string>> by_scope = {
        {"CylinderLinkage",
         {"k0", "kc", "ks", "branch", "max_length_angle", "min_length_angle", "min_length", "max_length",
          "neutral_length", "direction"}},
        {"CylinderSpec", {"paper", "min_length", "max_length", "has_areas"}},
        {"Mechanism",
         {"reference", "chain", "steer", "rear_pitch", "front_pitch", "cylinder", "roll_limits", "joint_ranges"}},
        {"ModeError", {"ModeError", "mode", "joint"}},
        {"Articulation", {"mechanism", "mode", "joints", "cylinder_lengths"}},
        {"UnreachableError", {"UnreachableError", "nearest"}},
        {"OilVolume", {"net"}},
        {"OilVolumes", {"rear_pitch_total", "total"}},
        {"RangeSamples", {"valid_count"}},
        {"WorkspaceBounds", {"extent"}},
        {"WorkspaceVoxels", {"occupied_count", "occupied_volume"}},
    };
    std::set<std::string> names = {
        "pin_dimensions",  // any Mechanism's pins
        "pin_layout",      // any Mechanism's pins, placed on the chain (pins.hpp)
        "to_urdf",         // any Mechanism's description; `free` is a bool
        "to_mjcf",
        "min_turning_radius",  // at the ends of a Mechanism's steer range
        // A stroke limit exactly at a dead centre is its only error (std::domain_error, tested in
        // test_tolerance.cpp); no bad argument can be passed.
        "range_sensitivity",
        // No argument; its one error, a malformed ASMKIN_NUM_THREADS, is read once a process: tested in
        // test_parallel.cpp in processes of its own (ctest threads_env_bad).
        "num_threads",
    };
    for (const auto& [scope, members] : by_scope)
        for (const std::string& m : members) names.insert(std::string(scope).append("::").append(m));
    return names;
}();

}  // namespace

TEST_CASE("errors.md: every C++ row gets its outcome", "[errors]") {
    REQUIRE(rows().size() > 100);
    for (const Row& row : rows()) {
        DYNAMIC_SECTION(row.id << ": " << row.entry << ", " << row.input) {
            INFO("outcome column: " << row.outcome);
            const std::vector<const Case*> c = cases_of(row);
            if (c.size() != 1) FAIL(c.size() << " cases take " << row.id << " (its own, by id, and the families')");
            check_row(row, *c.front());
        }
    }
}

TEST_CASE("errors.md: every case has a row, and the ids are unique", "[errors]") {
    std::set<std::string> ids;
    for (const Row& row : rows()) {
        INFO(row.id);
        CHECK(ids.insert(row.id).second);
    }
    for (const auto& [id, run] : cases()) {
        INFO("case " << id << " has no row in docs/errors.md");
        CHECK(ids.count(id) == 1);
    }
    for (const auto& [takes, family] : families)
        CHECK(std::any_of(rows().begin(), rows().end(), takes));  // a family of no row
    std::cout << "docs/errors.md: " << rows().size() << " C++ rows run, " << cases().size() << " cases\n";
}

TEST_CASE("errors.md: every public entry point of the headers has a row", "[errors]") {
    const std::set<std::string> names = public_entry_points();
    // The parse finds what it must (members, constructors, nested namespaces, operator()) and skips
    // private members, so that an empty or broken parse cannot pass.
    for (const char* known : {"Mechanism::joint_angle", "Articulation::Articulation", "paper::corrected::eq27_alpha2",
                              "RangeSensitivity::operator()", "forward_batch", "WorkspaceGrid::size", "to_string"}) {
        INFO(known);
        CHECK(names.count(known) == 1);
    }
    CHECK(names.count("Articulation::move_to") == 0);
    const std::set<std::string> covered = covered_entry_points();
    for (const std::string& name : names) {
        if (no_input.count(name)) continue;
        INFO(name << " is public in cpp/include/asmkin but named in no row of docs/errors.md (or add it to no_input)");
        CHECK(covered.count(name) == 1);
    }
    for (const std::string& name : no_input) {
        INFO(name << " is in no_input but not a public entry point");
        CHECK(names.count(name) == 1);
    }
}
