#pragma once
/// The project's one class palette, for the pictures and the viewer colours of the classified
/// clouds. Nothing decodes a class from a colour: a classified cloud carries its class as its own
/// PLY property (report/run_clouds.hpp), so the palette may change freely.
#include <array>
#include <cstdint>

#include "dynobs/core/types.hpp"

namespace dynobs {

/// Colour of a filtered point that belongs to no object.
inline constexpr std::array<std::uint8_t, 3> kNoObjectColour{90, 90, 90};

/// Colour (RGB) of a point of an object of class c (the paper's figures: static red, dynamic
/// yellow, people blue; uncertain light grey).
constexpr std::array<std::uint8_t, 3> ClassColour(ObjectClass c) {
    switch (c) {
        case ObjectClass::kStatic:
            return {220, 40, 40};
        case ObjectClass::kDynamic:
            return {255, 200, 0};
        case ObjectClass::kUncertain:
            return {180, 180, 180};
        case ObjectClass::kPerson:
            return {30, 110, 255};
    }
    return kNoObjectColour;
}

}  // namespace dynobs
