#include "asmkin/pins.hpp"

namespace asmkin {

PinLayout pin_layout(const Mechanism& mechanism) {
    const ChainLengths& l = mechanism.chain();
    const SteerGeometry& s = mechanism.steer();
    const RearPitchGeometry& r = mechanism.rear_pitch();
    const FrontPitchGeometry& f = mechanism.front_pitch();
    // Out of the planes of Figs. 4(b), 6 and 7 the paper is silent: the rear pitch pair at y = ±ab/2 of the
    // steer (pins.hpp, docs/drawing.md).
    const double w = s.ab / 2;
    const auto steer = [&](char fixed, char moving, double side) {  // side −1: right (y < 0), +1: left
        return CylinderPins{fixed, 2, {l.l2 - s.gf, side * s.ab / 2, 0.0}, moving, 3, {s.ge, side * s.cd / 2, 0.0}};
    };
    const auto rear_pitch = [&](double y) {
        return CylinderPins{'E', 1, {l.l1 + r.bc - r.de, y, r.cd}, 'F', 2, {-r.ab, y, r.af}};
    };
    return {steer('B', 'C', -1.0), steer('A', 'D', 1.0), rear_pitch(-w), rear_pitch(w),
            CylinderPins{'C', 4, {f.ab, 0.0, f.bc}, 'D', 5, {-l.l4, 0.0, f.ad}}};
}

}  // namespace asmkin
