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
        case FeatureClass::ground: return "ground";
        case FeatureClass::rail_motorway: return "rail_motorway";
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
        case CellClass::forest: return "forest";
        case CellClass::scrub: return "scrub";
        case CellClass::grass: return "grass";
        case CellClass::wetland: return "wetland";
        case CellClass::loose: return "loose";
        case CellClass::rock: return "rock";
        case CellClass::built: return "built";
        case CellClass::steep: return "steep";
        case CellClass::ford: return "ford";
        case CellClass::barrier: return "barrier";
    }
    return "?";
}

std::string_view to_string(GroundClass g) {
    switch (g) {
        case GroundClass::open: return "open";
        case GroundClass::forest: return "forest";
        case GroundClass::scrub: return "scrub";
        case GroundClass::grass: return "grass";
        case GroundClass::wetland: return "wetland";
        case GroundClass::loose: return "loose";
        case GroundClass::rock: return "rock";
        case GroundClass::built: return "built";
    }
    return "?";
}

std::optional<GroundClass> ground_class_from_string(std::string_view name) {
    for (int i = 0; i < kGroundClassCount; ++i) {
        const auto g = static_cast<GroundClass>(i);
        if (to_string(g) == name) return g;
    }
    return std::nullopt;
}

std::optional<CellClass> cell_class_from_string(std::string_view name) {
    for (int i = 0; i < kCellClassCount; ++i) {
        const auto c = static_cast<CellClass>(i);
        if (to_string(c) == name) return c;
    }
    if (const auto g = ground_class_from_string(name)) return ground_cell(*g);
    return std::nullopt;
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
        case CellClass::forest: return {40, 100, 50, 110};
        case CellClass::scrub: return {120, 150, 60, 110};
        case CellClass::grass: return {170, 210, 110, 90};
        case CellClass::wetland: return {80, 170, 170, 130};
        case CellClass::loose: return {230, 210, 140, 120};
        case CellClass::rock: return {150, 140, 130, 120};
        case CellClass::built: return {200, 150, 150, 100};
        case CellClass::steep: return {250, 60, 160, 200};
        case CellClass::ford: return {0, 200, 220, 255};
        case CellClass::barrier: return {120, 40, 140, 255};
    }
    return {0, 0, 0, 0};
}

}  // namespace offroad::map
