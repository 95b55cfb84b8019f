#pragma once
// The hydraulic cylinder type: its pin-to-pin length range and, optionally, its bore and rod diameters.

#include <optional>

namespace asmkin {

// A cylinder type described by its pin-to-pin lengths (section 5: "stroke length 53 mm and mounting
// distance 150 mm"). The mounting distance is the fully retracted pin-to-pin length.
//
// The diameters are not in the paper. They are optional and go together (both or neither): with them the
// type has a piston area (cap side) and an annulus area (rod side), which the oil volumes and the
// pressure-to-torque relations of transmission.hpp need (docs/modes.md).
struct CylinderSpec {
    double retracted_length;                // pin-to-pin length fully retracted, the "mounting distance" [m]
    double stroke;                          // extension from fully retracted to fully extended [m]
    std::optional<double> bore_diameter{};  // piston (bore) diameter D [m]; not in the paper
    std::optional<double> rod_diameter{};   // piston rod diameter d < D [m]; not in the paper

    // The paper's type: 0.150 m retracted, 0.053 m stroke (section 5), no diameters.
    static CylinderSpec paper() { return {0.150, 0.053}; }

    // The stroke ends: fully retracted and fully extended pin-to-pin lengths [m].
    double min_length() const { return retracted_length; }
    double max_length() const { return retracted_length + stroke; }

    // True if min_length() ≤ length ≤ max_length().
    bool contains(double length) const { return length >= min_length() && length <= max_length(); }

    // True if both diameters are given, so that the areas below exist.
    bool has_areas() const { return bore_diameter.has_value() && rod_diameter.has_value(); }

    // The piston area π/4·D² [m²], on which the cap-side pressure acts (not in the paper).
    // Throws std::invalid_argument if the diameters are not given.
    double piston_area() const;

    // The annulus area π/4·(D² − d²) [m²], on which the rod-side pressure acts (not in the paper).
    // Throws std::invalid_argument if the diameters are not given.
    double annulus_area() const;

    // Throws std::invalid_argument naming the first field that is not positive and finite, a diameter
    // given without the other, a diameter not less than retracted_length (with detail::metres_advice: a
    // value in mm), or a rod diameter not less than the bore diameter.
    void validate() const;
    bool operator==(const CylinderSpec& other) const;
    bool operator!=(const CylinderSpec& other) const { return !(*this == other); }
};

}  // namespace asmkin
