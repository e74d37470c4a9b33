#include "offroad/map/classes.hpp"

namespace offroad::map {

std::string_view to_string(FeatureClass c) {
    switch (c) {
        case FeatureClass::trail: return "trail";
        case FeatureClass::road: return "road";
        case FeatureClass::obstacle: return "obstacle";
        case FeatureClass::water: return "water";
        case FeatureClass::tree: return "tree";
        case FeatureClass::restricted: return "restricted";
        case FeatureClass::passable: return "passable";
    }
    return "?";
}

std::string_view to_string(CellClass c) {
    switch (c) {
        case CellClass::free: return "free";
        case CellClass::trail: return "trail";
        case CellClass::road: return "road";
        case CellClass::obstacle: return "obstacle";
        case CellClass::water: return "water";
        case CellClass::tree: return "tree";
        case CellClass::restricted: return "restricted";
        case CellClass::outside: return "outside";
    }
    return "?";
}

std::optional<FeatureClass> feature_class_from_string(std::string_view name) {
    for (int i = 0; i < kFeatureClassCount; ++i) {
        const auto c = static_cast<FeatureClass>(i);
        if (to_string(c) == name) return c;
    }
    if (name == "building") return FeatureClass::obstacle;
    if (name == "keepout" || name == "keep-out") return FeatureClass::restricted;
    return std::nullopt;
}

Rgba cell_colour(CellClass c) {
    switch (c) {
        case CellClass::free: return {0, 0, 0, 0};
        case CellClass::trail: return {230, 150, 40, 255};
        case CellClass::road: return {160, 160, 160, 255};
        case CellClass::obstacle: return {220, 30, 30, 255};
        case CellClass::water: return {30, 90, 230, 255};
        case CellClass::tree: return {20, 130, 40, 255};
        case CellClass::restricted: return {170, 40, 200, 255};
        case CellClass::outside: return {40, 40, 40, 255};
    }
    return {0, 0, 0, 0};
}

}  // namespace offroad::map
