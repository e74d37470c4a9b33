#pragma once
// The start/goal text the user gives: one LON,LAT[,BEARING] endpoint (--start, --goal) and the
// batch pairs CSV (offroad-plan plan --pairs, offroad-bench pairs), parsed with one-line errors.

#include <istream>
#include <string>
#include <vector>

#include "offroad/route/route.hpp"

namespace offroad::route {

/// A start and a goal as the user gave them.
struct PairRow {
    Endpoint start;
    Endpoint goal;
};

/// The header line a pairs CSV must start with.
inline constexpr const char* kPairsHeader =
    "start_lon,start_lat,start_bearing,goal_lon,goal_lat,goal_bearing";

/// "LON,LAT[,BEARING]" in degrees (a trailing comma = no bearing); the bearing is wrapped to
/// [0, 360). Throws common::InputError "--WHAT TEXT: ..." when a field is not a finite number,
/// there are not 2 or 3 of them, or the longitude / latitude is out of range.
Endpoint parse_endpoint(const std::string& text, const char* what);

/// The rows of a pairs CSV read from `in` (kPairsHeader, then six fields per row, bearings may be
/// empty; blank lines and trailing CR / spaces ignored). Throws common::InputError
/// "NAME: line N: ..." (or "NAME: ..." for the header) on the first bad line.
std::vector<PairRow> read_pairs(std::istream& in, const std::string& name);

/// read_pairs() of a file; a missing, unreadable or special file (common::input_file_problem) is
/// an InputError naming it.
std::vector<PairRow> read_pairs_file(const std::string& path);

}  // namespace offroad::route
