// route::parse_endpoint and route::read_pairs: what the CLI's --start/--goal and --pairs accept,
// and the one-line errors for what they refuse.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "offroad/common/error.hpp"
#include "offroad/route/pairs_csv.hpp"

namespace {

using namespace offroad;

std::string error_of(const std::string& csv) {
    std::istringstream in(csv);
    try {
        route::read_pairs(in, "p.csv");
    } catch (const common::InputError& e) {
        return e.what();
    }
    return "";
}

const std::string kHeader = std::string(route::kPairsHeader) + "\n";

TEST(PairsCsv, ReadsRowsWithAndWithoutBearings) {
    std::istringstream in(kHeader + "20.5,-34.0,90,20.6,-34.1,370\r\n\n20.5,-34.0,,20.6,-34.1,\n");
    const auto rows = route::read_pairs(in, "p.csv");
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_DOUBLE_EQ(rows[0].start.lon_deg, 20.5);
    EXPECT_DOUBLE_EQ(rows[0].goal.lat_deg, -34.1);
    EXPECT_DOUBLE_EQ(*rows[0].start.bearing_deg, 90.0);
    EXPECT_DOUBLE_EQ(*rows[0].goal.bearing_deg, 10.0);  // wrapped to [0, 360)
    EXPECT_FALSE(rows[1].start.bearing_deg);
    EXPECT_FALSE(rows[1].goal.bearing_deg);
}

TEST(PairsCsv, RefusesBadFilesWithTheLine) {
    EXPECT_EQ(error_of(""), "p.csv: pairs file is empty");
    EXPECT_EQ(error_of("lon,lat\n"), "p.csv: header must be " + std::string(route::kPairsHeader));
    EXPECT_EQ(error_of(kHeader + "20.5,-34.0,90,20.6,-34.1\n"), "p.csv: line 2: expected 6 fields");
    EXPECT_EQ(error_of(kHeader + "20.5,-34.0,90,20.6,-34.1,1\n1,2,3,4,5,6,7\n"),
              "p.csv: line 3: expected 6 fields");
    EXPECT_EQ(error_of(kHeader + "nan,-34.0,90,20.6,-34.1,1\n"),
              "p.csv: line 2: --start nan,-34.0,90: expected LON,LAT[,BEARING] in degrees");
    EXPECT_EQ(error_of(kHeader + "20.5,-34.0,90,20.6,-95,1\n"),
              "p.csv: line 2: --goal 20.6,-95,1: longitude or latitude out of range");
    EXPECT_EQ(error_of(kHeader + "20.5,-34.0,inf,20.6,-34.1,1\n"),
              "p.csv: line 2: --start 20.5,-34.0,inf: expected LON,LAT[,BEARING] in degrees");
    EXPECT_EQ(error_of(kHeader + "20.5x,-34.0,9,20.6,-34.1,1\n"),
              "p.csv: line 2: --start 20.5x,-34.0,9: expected LON,LAT[,BEARING] in degrees");
}

TEST(PairsCsv, EndpointText) {
    const auto e = route::parse_endpoint("20.5,-34,-90", "start");
    EXPECT_DOUBLE_EQ(e.lon_deg, 20.5);
    EXPECT_DOUBLE_EQ(*e.bearing_deg, 270.0);
    EXPECT_FALSE(route::parse_endpoint("20.5,-34,", "goal").bearing_deg);
    EXPECT_THROW(route::parse_endpoint("20.5", "start"), common::InputError);
    EXPECT_THROW(route::parse_endpoint("1,2,3,4", "start"), common::InputError);
    EXPECT_THROW(route::parse_endpoint("181,0", "start"), common::InputError);
    EXPECT_THROW(route::parse_endpoint("", "start"), common::InputError);
    EXPECT_THROW(route::read_pairs_file("/nonexistent/p.csv"), common::InputError);
}

}  // namespace
