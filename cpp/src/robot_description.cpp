#include "asmkin/robot_description.hpp"

#include <array>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "asmkin/detail/check.hpp"
#include "asmkin/pins.hpp"
#include "asmkin/version.hpp"

namespace asmkin {

namespace {

// ---- the one description of the bodies, joints and pins, which both writers print --------------------

enum class Shape { box, cylinder, sphere };

struct Geom {
    Shape shape;
    Eigen::Vector3d pos;  // centre in the body's frame [m]
    // box: the half sizes along x, y, z; cylinder: radius, half length; sphere: radius [m]
    std::array<double, 3> size;
    char axis;  // the cylinder's axis, 'x', 'y' or 'z' (boxes and spheres: 'z')
    const char* material;
};

struct Site {
    std::string name;
    Eigen::Vector3d pos;  // in the body's frame [m]
};

struct Hinge {
    const char* name;
    char axis;      // 'x', 'y' or 'z' of the body's frame
    double lo, hi;  // range [rad]
};

struct Body {
    std::string name;
    int parent;                  // index into the body list; −1 for the root
    int frame;                   // the paper's frame number 1 … 5, or 0 for a body that is none
    Eigen::Vector3d pos;         // origin in the parent's frame [m], before the hinge turns it
    std::optional<Hinge> hinge;  // none: fixed to the parent
    std::vector<Geom> geoms;
    std::vector<Site> pins;
};

struct Tendon {
    std::string name;
    std::string from, to;  // site names
};

struct Description {
    std::vector<Body> bodies;
    std::vector<Tendon> tendons;
    double min_length, max_length;  // the cylinders' stroke [m]
    double pin_radius;              // of the pin spheres and the sites [m]
};

// The five cylinders of pin_layout() with their names (the tendons' and the pins' prefixes).
std::array<std::pair<const char*, const CylinderPins*>, 5> cylinders(const PinLayout& p) {
    return {{{"steer_right", &p.steer_right},
             {"steer_left", &p.steer_left},
             {"rear_pitch_right", &p.rear_pitch_right},
             {"rear_pitch_left", &p.rear_pitch_left},
             {"front_pitch", &p.front_pitch}}};
}

Description describe(const Mechanism& m) {
    const ChainLengths& l = m.chain();
    const JointRanges& r = m.joint_ranges();
    // Not in the paper (docs/formats.md): the units' width and height as the drawings' (plotting.UNIT_WIDTH,
    // UNIT_HEIGHT: 2/3 and 1/2 of the half length), the blocks as wide as the rear pitch pair (2w, w = ab/2
    // of the steer, pins.hpp) and w high, the front pitch shaft of radius w/2 and length 2w, pins of radius w/8.
    const double w = m.steer().ab / 2;
    const auto unit = [](double half) { return Geom{Shape::box, {0, 0, 0}, {half, half / 3, half / 4}, 'z', "unit"}; };
    const auto block = [w](double length) {
        return Geom{Shape::box, {length / 2, 0, 0}, {length / 2, w, w / 2}, 'z', "block"};
    };
    Description d;
    d.bodies = {
        {"rear_unit", -1, 1, {0, 0, 0}, std::nullopt, {unit(l.l1)}, {}},
        // eq. (2): ¹T₂ = Trans(l1, 0, 0) Rot(y, θr)
        {"yaw_pitch_block",
         0,
         2,
         {l.l1, 0, 0},
         Hinge{"theta_r", 'y', r.rear_pitch.lo, r.rear_pitch.hi},
         {block(l.l2)},
         {}},
        // eq. (3): ²T₃ = Trans(l2, 0, 0) Rot(z, φ)
        {"rear_roll_block", 1, 3, {l.l2, 0, 0}, Hinge{"phi", 'z', r.steer.lo, r.steer.hi}, {block(l.l3)}, {}},
        // eq. (4): ³T₄ = Trans(l3, 0, 0) Rot(x, ψ)
        {"front_roll_block",
         2,
         4,
         {l.l3, 0, 0},
         Hinge{"psi", 'x', m.roll_limits().lo, m.roll_limits().hi},
         {Geom{Shape::cylinder, {0, 0, 0}, {w / 2, w, 0}, 'y', "block"}},
         {}},
        // eq. (5): ⁴T₅ = Rot(y, θf) Trans(l4, 0, 0), the rotation first: a body turned about O4, then frame 5
        {"front_unit_pitch", 3, 0, {0, 0, 0}, Hinge{"theta_f", 'y', r.front_pitch.lo, r.front_pitch.hi}, {}, {}},
        {"front_unit", 4, 5, {l.l4, 0, 0}, std::nullopt, {unit(l.l4)}, {}},
    };
    const auto body_of_frame = [&d](int frame) -> Body& {
        for (Body& b : d.bodies)
            if (b.frame == frame) return b;
        throw std::logic_error("robot_description: no body of frame " + std::to_string(frame));
    };
    const PinLayout pins = pin_layout(m);
    for (const auto& [name, p] : cylinders(pins)) {
        const std::string prefix = std::string(name) + "_";
        Tendon t{name, prefix + p->fixed_letter, prefix + p->moving_letter};
        body_of_frame(p->fixed_frame).pins.push_back({t.from, p->fixed_pin});
        body_of_frame(p->moving_frame).pins.push_back({t.to, p->moving_pin});
        d.tendons.push_back(std::move(t));
    }
    d.min_length = m.cylinder().min_length();
    d.max_length = m.cylinder().max_length();
    d.pin_radius = w / 8;
    return d;
}

// ---- text ----------------------------------------------------------------------------------------

// The shortest text that reads back as the same double.
std::string num(double value) { return detail::format(value); }

std::string vec(const Eigen::Vector3d& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }

std::string unit_axis(char axis) { return axis == 'x' ? "1 0 0" : axis == 'y' ? "0 1 0" : "0 0 1"; }

constexpr double pi = 3.141592653589793;

constexpr const char* materials[][2] = {
    {"unit", "0.7 0.7 0.7 1"}, {"block", "0.35 0.35 0.35 1"}, {"pin", "0.8 0.1 0.1 1"}};

std::string header_comment(const char* format) {
    return std::string("<!-- asmkin ") + ASMKIN_VERSION_STRING + ": the articulated steering mechanism as " + format +
           ", generated by asmkin (docs/formats.md). Lengths in m, angles in rad. -->\n";
}

// ---- URDF --------------------------------------------------------------------------------------------

void urdf_visual(std::ostringstream& out, const Geom& g) {
    // A URDF cylinder lies along z: turned onto x by Rot(y, π/2), onto y by Rot(x, π/2).
    const std::string rpy = g.shape != Shape::cylinder ? "0 0 0"
                            : g.axis == 'x'            ? "0 " + num(pi / 2) + " 0"
                            : g.axis == 'y'            ? num(pi / 2) + " 0 0"
                                                       : "0 0 0";
    out << "    <visual>\n      <origin xyz=\"" << vec(g.pos) << "\" rpy=\"" << rpy << "\"/>\n      <geometry>";
    if (g.shape == Shape::box)
        out << "<box size=\"" << num(2 * g.size[0]) << " " << num(2 * g.size[1]) << " " << num(2 * g.size[2]) << "\"/>";
    else if (g.shape == Shape::cylinder)
        out << "<cylinder radius=\"" << num(g.size[0]) << "\" length=\"" << num(2 * g.size[1]) << "\"/>";
    else
        out << "<sphere radius=\"" << num(g.size[0]) << "\"/>";
    out << "</geometry>\n      <material name=\"" << g.material << "\"/>\n    </visual>\n";
}

void urdf_link(std::ostringstream& out, const std::string& name, const std::vector<Geom>& geoms) {
    if (geoms.empty()) {
        out << "  <link name=\"" << name << "\"/>\n";
        return;
    }
    out << "  <link name=\"" << name << "\">\n";
    for (const Geom& g : geoms) urdf_visual(out, g);
    out << "  </link>\n";
}

void urdf_fixed(std::ostringstream& out, const std::string& name, const std::string& parent, const std::string& child,
                const Eigen::Vector3d& pos) {
    out << "  <joint name=\"" << name << "\" type=\"fixed\">\n    <parent link=\"" << parent
        << "\"/>\n    <child link=\"" << child << "\"/>\n    <origin xyz=\"" << vec(pos)
        << "\" rpy=\"0 0 0\"/>\n  </joint>\n";
}

// ---- MJCF --------------------------------------------------------------------------------------------

// The opening of body `b` in MJCF, with its joints, geoms and sites; its children follow, then `</body>`.
void mjcf_open(std::ostringstream& out, const Description& d, const Body& b, bool free, const std::string& in) {
    out << in << R"(<body name=")" << b.name << R"(" pos=")" << vec(b.pos) << "\">\n";
    if (b.parent < 0 && free) out << in << "  <freejoint name=\"rear_unit_free\"/>\n";
    if (b.hinge)
        out << in << R"(  <joint name=")" << b.hinge->name << R"(" type="hinge" axis=")" << unit_axis(b.hinge->axis)
            << R"(" limited="true" range=")" << num(b.hinge->lo) << " " << num(b.hinge->hi) << "\"/>\n";
    for (const Geom& g : b.geoms) {
        out << in << R"(  <geom name=")" << b.name << R"(" pos=")" << vec(g.pos) << R"(" material=")" << g.material
            << "\" ";
        if (g.shape == Shape::box)
            out << R"(type="box" size=")" << num(g.size[0]) << " " << num(g.size[1]) << " " << num(g.size[2]) << "\"";
        else if (g.shape == Shape::cylinder)
            out << R"(type="cylinder" size=")" << num(g.size[0]) << " " << num(g.size[1]) << R"(" zaxis=")"
                << unit_axis(g.axis) << "\"";
        else
            out << R"(type="sphere" size=")" << num(g.size[0]) << "\"";
        out << "/>\n";
    }
    if (b.frame > 0)
        out << in << R"(  <site name="O)" << b.frame << R"(" pos="0 0 0" size=")" << num(d.pin_radius) << "\"/>\n";
    for (const Site& s : b.pins)
        out << in << R"(  <site name=")" << s.name << R"(" pos=")" << vec(s.pos) << R"(" size=")" << num(d.pin_radius)
            << "\" material=\"pin\"/>\n";
}

// The bodies nested as in the tree, from `depth` (in two-space indents) on. describe() lists every body after
// its parent and each subtree together (depth first), so a body's parent is the innermost body still open
// once the bodies that are not its ancestors are closed.
void mjcf_bodies(std::ostringstream& out, const Description& d, bool free, int depth) {
    std::vector<int> open;  // the bodies whose </body> is still to come, the innermost last
    const auto indent = [depth, &open] {
        return std::string(2 * (static_cast<std::size_t>(depth) + open.size()), ' ');
    };
    for (std::size_t i = 0; i < d.bodies.size(); ++i) {
        const Body& b = d.bodies[i];
        while (!open.empty() && open.back() != b.parent) {
            open.pop_back();
            out << indent() << "</body>\n";
        }
        if (open.empty() != (b.parent < 0))
            throw std::logic_error("robot_description: " + b.name + " before its parent");
        mjcf_open(out, d, b, free, indent());
        open.push_back(static_cast<int>(i));
    }
    while (!open.empty()) {
        open.pop_back();
        out << indent() << "</body>\n";
    }
}

}  // namespace

std::string to_urdf(const Mechanism& mechanism) {
    const Description d = describe(mechanism);
    std::ostringstream out;
    out << "<?xml version=\"1.0\"?>\n" << header_comment("URDF: an open chain, with the cylinder pins as fixed frames");
    out << "<robot name=\"asmkin\">\n";
    for (const auto& [name, rgba] : materials)
        out << "  <material name=\"" << name << "\"><color rgba=\"" << rgba << "\"/></material>\n";
    out << "  <!-- The paper gives no joint efforts or velocities: effort=\"0\" velocity=\"0\" means not given. -->\n";
    for (const Body& b : d.bodies) {
        urdf_link(out, b.name, b.geoms);
        if (b.parent >= 0) {
            const std::string& parent = d.bodies[static_cast<std::size_t>(b.parent)].name;
            if (b.hinge) {
                out << "  <joint name=\"" << b.hinge->name << "\" type=\"revolute\">\n    <parent link=\"" << parent
                    << "\"/>\n    <child link=\"" << b.name << "\"/>\n    <origin xyz=\"" << vec(b.pos)
                    << "\" rpy=\"0 0 0\"/>\n    <axis xyz=\"" << unit_axis(b.hinge->axis) << "\"/>\n    <limit lower=\""
                    << num(b.hinge->lo) << "\" upper=\"" << num(b.hinge->hi)
                    << "\" effort=\"0\" velocity=\"0\"/>\n  </joint>\n";
            } else {
                urdf_fixed(out, b.name + "_joint", parent, b.name, b.pos);
            }
        }
        for (const Site& s : b.pins) {
            urdf_link(out, s.name, {Geom{Shape::sphere, {0, 0, 0}, {d.pin_radius, 0, 0}, 'z', "pin"}});
            urdf_fixed(out, s.name + "_joint", b.name, s.name, s.pos);
        }
    }
    out << "</robot>\n";
    return out.str();
}

std::string to_mjcf(const Mechanism& mechanism, bool free) {
    const Description d = describe(mechanism);
    std::ostringstream out;
    out << header_comment(free ? "MJCF, the rear unit free" : "MJCF, the rear unit fixed");
    out << "<mujoco model=\"asmkin\">\n  <compiler angle=\"radian\" autolimits=\"true\"/>\n";
    // implicitfast integrates the actuators' damping kv implicitly (stiff, as a hydraulic cylinder is).
    out << "  <option integrator=\"implicitfast\"/>\n";
    out << "  <!-- The paper gives no masses: the geoms at MuJoCo's default density, 1000 kg/m^3. No contacts: the "
           "joint ranges are the stops. -->\n";
    out << "  <default>\n    <geom density=\"1000\" contype=\"0\" conaffinity=\"0\"/>\n  </default>\n";
    out << "  <asset>\n";
    for (const auto& [name, rgba] : materials)
        out << "    <material name=\"" << name << "\" rgba=\"" << rgba << "\"/>\n";
    out << "  </asset>\n  <worldbody>\n";
    mjcf_bodies(out, d, free, 2);
    out << "  </worldbody>\n  <tendon>\n";
    const std::string stroke = num(d.min_length) + " " + num(d.max_length);
    for (const Tendon& t : d.tendons)
        out << R"(    <spatial name=")" << t.name << R"(" limited="true" range=")" << stroke
            << "\">\n      <site site=\"" << t.from << "\"/>\n      <site site=\"" << t.to << "\"/>\n    </spatial>\n";
    out << "  </tendon>\n  <!-- A control is a commanded cylinder length [m]. kp and kv are chosen, not the "
           "paper's. -->\n  <actuator>\n";
    for (const Tendon& t : d.tendons)
        out << R"(    <position name=")" << t.name << R"(" tendon=")" << t.name << R"(" kp="1e7" kv="1e6" )"
            << R"(ctrllimited="true" ctrlrange=")" << stroke << "\"/>\n";
    out << "  </actuator>\n</mujoco>\n";
    return out.str();
}

}  // namespace asmkin
