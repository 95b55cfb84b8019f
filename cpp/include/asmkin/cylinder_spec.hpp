#pragma once
// The hydraulic cylinder type: its pin-to-pin length range.

namespace asmkin {

// A cylinder type described by its pin-to-pin lengths (section 5: "stroke length 53 mm and mounting
// distance 150 mm"). The mounting distance is the fully retracted pin-to-pin length.
struct CylinderSpec {
    double retracted_length;  // pin-to-pin length fully retracted, the "mounting distance" [m]
    double stroke;            // extension from fully retracted to fully extended [m]

    // The paper's type: 0.150 m retracted, 0.053 m stroke (section 5).
    static CylinderSpec paper() { return {0.150, 0.053}; }

    double min_length() const { return retracted_length; }
    double max_length() const { return retracted_length + stroke; }

    // True if min_length() ≤ length ≤ max_length().
    bool contains(double length) const { return length >= min_length() && length <= max_length(); }

    // Throws std::invalid_argument naming the first field that is not positive and finite.
    void validate() const;
    bool operator==(const CylinderSpec& other) const;
    bool operator!=(const CylinderSpec& other) const { return !(*this == other); }
};

}  // namespace asmkin
