// Tests for the map's rule tables (offroad/map/tag_rules.hpp): the README's table is the code's,
// the effects table is in FeatureClass order and says what the map builder and the ground check do.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "offroad/map/classify.hpp"
#include "offroad/map/tag_rules.hpp"

namespace {

using offroad::map::FeatureClass;

std::string readme_block() {
    std::ifstream in(std::string(OFFROAD_TEST_DATA_DIR) + "/../../README.md");
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    const std::string begin =
        "<!-- tag-rules:begin (generated: offroad::map::tag_rules_markdown) -->\n";
    const std::string end = "<!-- tag-rules:end -->";
    const auto b = text.find(begin);
    const auto e = text.find(end);
    if (b == std::string::npos || e == std::string::npos || e < b) return "(no markers)";
    return text.substr(b + begin.size(), e - b - begin.size());
}

TEST(TagRules, TheReadmeTableIsTheCodesTable) {
    const std::string want = offroad::map::tag_rules_markdown();
    EXPECT_EQ(readme_block(), want) << "paste this between the README's tag-rules markers:\n"
                                    << want;
}

TEST(TagRules, EveryRuleHasARowAndEveryClassAnEffectInOrder) {
    const auto rules = offroad::map::tag_rules();
    const std::string md = offroad::map::tag_rules_markdown();
    std::size_t rows = 0;
    for (std::size_t p = md.find('\n'); p != std::string::npos; p = md.find('\n', p + 1)) ++rows;
    EXPECT_EQ(rows, rules.size() + 2);  // header, separator, one row per rule
    const auto effects = offroad::map::class_effects();
    ASSERT_EQ(effects.size(), static_cast<std::size_t>(offroad::map::kFeatureClassCount));
    for (std::size_t i = 0; i < effects.size(); ++i)
        EXPECT_EQ(static_cast<std::size_t>(effects[i].cls), i);
}

TEST(TagRules, BlockingAndCarvingClasses) {
    using offroad::map::effect_of;
    for (const auto c : {FeatureClass::obstacle, FeatureClass::water, FeatureClass::tree,
                         FeatureClass::restricted, FeatureClass::rail_motorway})
        EXPECT_TRUE(effect_of(c).blocks) << offroad::map::to_string(c);
    for (const auto c :
         {FeatureClass::trail, FeatureClass::road, FeatureClass::passable, FeatureClass::ground})
        EXPECT_FALSE(effect_of(c).blocks) << offroad::map::to_string(c);
    // Restricted is painted last: nothing carves it.
    for (const auto& e : offroad::map::class_effects()) {
        if (e.cls != FeatureClass::restricted) {
            EXPECT_LT(e.stage, effect_of(FeatureClass::restricted).stage);
        }
    }
    using offroad::map::carves;
    // carves(carver class, bridge, tunnel, blocker class)
    EXPECT_TRUE(carves(FeatureClass::trail, true, false, FeatureClass::water));
    EXPECT_TRUE(carves(FeatureClass::trail, true, false, FeatureClass::rail_motorway));
    EXPECT_FALSE(carves(FeatureClass::trail, true, false, FeatureClass::obstacle));
    EXPECT_TRUE(carves(FeatureClass::road, true, true, FeatureClass::obstacle));  // a passage
    EXPECT_FALSE(carves(FeatureClass::road, true, true, FeatureClass::restricted));
    EXPECT_FALSE(carves(FeatureClass::road, false, false, FeatureClass::water));  // not a bridge
    EXPECT_FALSE(carves(FeatureClass::road, false, false, FeatureClass::rail_motorway));
    for (const auto c : {FeatureClass::obstacle, FeatureClass::water, FeatureClass::tree})
        EXPECT_TRUE(carves(FeatureClass::passable, false, false, c));
    EXPECT_FALSE(carves(FeatureClass::passable, false, false, FeatureClass::restricted));
    EXPECT_FALSE(carves(FeatureClass::obstacle, false, false, FeatureClass::water));
    // Off the ground: water and rails on bridges or underground; never a way, a building.
    using offroad::map::on_ground;
    EXPECT_FALSE(on_ground(FeatureClass::water, false, true));  // a culvert
    EXPECT_FALSE(on_ground(FeatureClass::rail_motorway, true, false));
    EXPECT_FALSE(on_ground(FeatureClass::rail_motorway, false, true));
    EXPECT_TRUE(on_ground(FeatureClass::rail_motorway, false, false));
    EXPECT_TRUE(on_ground(FeatureClass::trail, true, false));
    EXPECT_TRUE(on_ground(FeatureClass::obstacle, true, true));
}

TEST(TagRules, EachRuleIsTheFirstMatchForItsOwnExample) {
    // One example per rule, in the table's order: each must be classified by its own row.
    const std::vector<offroad::geo::Tags> examples = {
        {{"building", "yes"}},
        {{"barrier", "fence"}},
        {{"railway", "rail"}},
        {{"highway", "motorway"}},
        {{"highway", "trunk_link"}, {"motorroad", "yes"}},
        {{"highway", "trunk"}, {"motorroad", "yes"}},
        {{"access", "no"}},
        {{"highway", "track"}},
        {{"highway", "primary"}},
        {{"waterway", "river"}},
        {{"waterway", "ditch"}},
        {{"natural", "water"}},
        {{"natural", "tree"}},
        {{"natural", "cliff"}},
        {{"barrier", "hedge"}},
        {{"wetland", "marsh"}},
        {{"natural", "wood"}},
        {{"natural", "heath"}},
        {{"landuse", "farmland"}},
        {{"natural", "scree"}},
        {{"natural", "bare_rock"}},
        {{"landuse", "industrial"}},
    };
    const auto rules = offroad::map::tag_rules();
    ASSERT_EQ(examples.size(), rules.size());
    for (std::size_t i = 0; i < rules.size(); ++i) {
        EXPECT_EQ(offroad::map::match_tag_rule(examples[i]), &rules[i]) << rules[i].tags;
        const auto c = offroad::map::classify_by_tags(examples[i], {});
        ASSERT_TRUE(c.has_value()) << rules[i].tags;
        EXPECT_EQ(c->cls, rules[i].cls) << rules[i].tags;
    }
    EXPECT_EQ(offroad::map::match_tag_rule({{"building", "no"}}), nullptr);
    EXPECT_EQ(offroad::map::match_tag_rule({{"amenity", "bench"}}), nullptr);
    // Railways that are no longer railways, and a trunk road that is not a motorroad.
    for (const char* v :
         {"abandoned", "disused", "razed", "dismantled", "crossing", "level_crossing", "platform"})
        EXPECT_EQ(offroad::map::match_tag_rule({{"railway", v}}), nullptr) << v;
    EXPECT_EQ(offroad::map::classify_by_tags({{"highway", "trunk"}})->cls, FeatureClass::road);
    EXPECT_EQ(offroad::map::classify_by_tags({{"highway", "trunk"}, {"motorroad", "no"}})->cls,
              FeatureClass::road);
}

}  // namespace
