#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "TestWorlds.h"
#include "bgonav/dwa/Config.h"
#include "bgonav/dwa/DwaController.h"
#include "bgonav/world/Errors.h"

using namespace bgonav::dwa;

TEST(Config, EaDwaPresetHasTheThesisValues)
{
    const Config c = makePreset("ea-dwa");
    EXPECT_EQ(c.method, Method::Dwa);
    EXPECT_EQ(c.window, WindowKind::Horizon);
    EXPECT_DOUBLE_EQ(c.heading_weight, 0.05);
    EXPECT_DOUBLE_EQ(c.clearance_weight, 0.05);
    EXPECT_DOUBLE_EQ(c.velocity_weight, 0.35);
    EXPECT_DOUBLE_EQ(c.angular_change_weight, 0.15);
    EXPECT_TRUE(c.danger_ranges);
    EXPECT_DOUBLE_EQ(c.r1, 3.0);
    EXPECT_DOUBLE_EQ(c.r2, 2.0);
    EXPECT_DOUBLE_EQ(c.max_speed, 2.0);
    EXPECT_NEAR(c.max_yaw_rate, M_PI / 9, 1e-15);
    EXPECT_DOUBLE_EQ(c.max_accel, 0.2);
    EXPECT_NEAR(c.max_yaw_accel, 5 * M_PI / 18, 1e-15);
    EXPECT_GE(c.v_samples * c.w_samples, 400);
}

TEST(Config, DwaPresetIsTheClassicForm)
{
    const Config c = makePreset("dwa");
    EXPECT_EQ(c.window, WindowKind::Period);
    EXPECT_DOUBLE_EQ(c.angular_change_weight, 0.0);
    EXPECT_FALSE(c.danger_ranges);
    EXPECT_DOUBLE_EQ(c.heading_weight, 0.05);
    EXPECT_DOUBLE_EQ(c.velocity_weight, 0.35);
    EXPECT_FALSE(c.arrival_heading);  // classic Heading scores the end pose only
    EXPECT_TRUE(makePreset("ea-dwa").arrival_heading);
    EXPECT_EQ(makePreset("apf").method, Method::Apf);
}

TEST(Config, UnknownPresetNamesTheLocalField)
{
    try
    {
        makePreset("teb");
        FAIL() << "no throw";
    }
    catch (const bgonav::InputError &e)
    {
        EXPECT_EQ(e.field(), "local");
        EXPECT_NE(std::string(e.what()).find("teb"), std::string::npos);
    }
}

TEST(Config, SetParameterChangesTheNamedField)
{
    Config c = makePreset("ea-dwa");
    setParameter(c, "max_speed", 6.0);
    setParameter(c, "a1", 0.2);
    setParameter(c, "angular_change_weight", 0.0);
    setParameter(c, "danger_ranges", 0.0);
    setParameter(c, "r1", 5.0);
    setParameter(c, "v_samples", 7.0);
    setParameter(c, "window", std::string("period"));
    setParameter(c, "normalization", std::string("sum"));
    setParameter(c, "horizon", std::string("2.5"));
    setParameter(c, "replan_advance", std::string("false"));
    EXPECT_DOUBLE_EQ(c.max_speed, 6.0);
    EXPECT_DOUBLE_EQ(c.heading_weight, 0.2);
    EXPECT_DOUBLE_EQ(c.angular_change_weight, 0.0);
    EXPECT_FALSE(c.danger_ranges);
    EXPECT_DOUBLE_EQ(c.r1, 5.0);
    EXPECT_EQ(c.v_samples, 7);
    EXPECT_EQ(c.window, WindowKind::Period);
    EXPECT_EQ(c.normalization, Normalization::Sum);
    EXPECT_DOUBLE_EQ(c.horizon, 2.5);
    EXPECT_FALSE(c.replan_advance);
    // Every advertised name is accepted.
    for (const std::string &name : parameterNames())
    {
        Config probe = makePreset("ea-dwa");
        if (name == "window" || name == "normalization" || name == "method" || name == "angular_change_reference" ||
            name == "mover_prediction")
            continue;
        EXPECT_NO_THROW(setParameter(probe, name, name == "r1" ? 2.5 : 1.0)) << name;
    }
}

TEST(Config, SetParameterRejectsBadValuesNamingTheField)
{
    auto fieldOf = [](auto &&call) {
        try
        {
            call();
        }
        catch (const bgonav::InputError &e)
        {
            return e.field();
        }
        return std::string("<no throw>");
    };
    Config c = makePreset("ea-dwa");
    EXPECT_EQ(fieldOf([&] { setParameter(c, "max_sped", 1.0); }), "max_sped");
    EXPECT_EQ(fieldOf([&] { setParameter(c, "max_speed", std::nan("")); }), "max_speed");
    EXPECT_EQ(fieldOf([&] { setParameter(c, "max_speed", std::numeric_limits<double>::infinity()); }), "max_speed");
    EXPECT_EQ(fieldOf([&] { setParameter(c, "max_accel", -0.1); }), "max_accel");
    EXPECT_EQ(fieldOf([&] { setParameter(c, "dt", 0.0); }), "dt");
    EXPECT_EQ(fieldOf([&] { setParameter(c, "v_samples", 0.0); }), "v_samples");
    EXPECT_EQ(fieldOf([&] { setParameter(c, "w_samples", 2.5); }), "w_samples");
    EXPECT_EQ(fieldOf([&] { setParameter(c, "r2", 3.0); }), "r2");  // r1 = 3
    EXPECT_EQ(fieldOf([&] { setParameter(c, "r1", 1.5); }), "r1");  // r2 = 2
    EXPECT_EQ(fieldOf([&] { setParameter(c, "window", std::string("sideways")); }), "window");
    EXPECT_EQ(fieldOf([&] { setParameter(c, "heading_weight", std::string("abc")); }), "heading_weight");
    EXPECT_EQ(fieldOf([&] { setParameter(c, "danger_ranges", 2.0); }), "danger_ranges");
    // Nothing was changed by the failed calls.
    EXPECT_DOUBLE_EQ(c.max_speed, 2.0);
    EXPECT_DOUBLE_EQ(c.r1, 3.0);
    EXPECT_DOUBLE_EQ(c.r2, 2.0);
}

TEST(Config, ABadChoiceListsTheChoicesAndChangesNothing)
{
    Config c = makePreset("ea-dwa");
    const MoverPrediction before = c.mover_prediction;
    try
    {
        setParameter(c, "mover_prediction", std::string("psychic"));
        FAIL() << "no error for an unknown mover_prediction";
    }
    catch (const bgonav::InputError &e)
    {
        EXPECT_EQ(e.field(), "mover_prediction");
        EXPECT_NE(std::string(e.what()).find("expected constant_velocity, reversible or track, got 'psychic'"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_EQ(c.mover_prediction, before);
    try
    {
        setParameter(c, "method", std::string("mpc"));
        FAIL() << "no error for an unknown method";
    }
    catch (const bgonav::InputError &e)
    {
        EXPECT_NE(std::string(e.what()).find("expected dwa or apf, got 'mpc'"), std::string::npos) << e.what();
    }
    setParameter(c, "angular_change_reference", std::string("line_of_sight"));
    EXPECT_EQ(c.angular_change_reference, AngularReference::LineOfSight);
}

TEST(Config, ApplyParametersIsOrderIndependentAndValidatesTheResult)
{
    Config c = makePreset("ea-dwa");
    applyParameters(c, {{"r1", "1.5"}, {"r2", "1.0"}}, "scenario.yaml");
    EXPECT_DOUBLE_EQ(c.r1, 1.5);
    EXPECT_DOUBLE_EQ(c.r2, 1.0);
    try
    {
        applyParameters(c, {{"r2", "4.0"}}, "scenario.yaml");
        FAIL() << "no throw";
    }
    catch (const bgonav::InputError &e)
    {
        EXPECT_EQ(e.file(), "scenario.yaml");
        EXPECT_EQ(e.field(), "r2");
    }
    EXPECT_DOUBLE_EQ(c.r2, 1.0);  // unchanged after a failure
    EXPECT_THROW(applyParameters(c, {{"sub_step", "5"}}), bgonav::InputError);  // > horizon
}

TEST(Config, SampleCountsTakeEffectInTheController)
{
    Config c = makePreset("dwa");
    setParameter(c, "v_samples", 3.0);
    setParameter(c, "w_samples", 5.0);  // symmetric odd: w = 0 is sampled exactly
    test::BoxClearance free;
    DwaController controller(c, free);
    controller.setKeyPoints({{0, 0}, {10, 0}});
    EXPECT_EQ(controller.step(UavState{0, 0, 0, 1.0, 0.0}, {}).candidates, 15u);
    setParameter(c, "w_samples", 4.0);  // even: an exact w = 0 is added per v
    DwaController even(c, free);
    even.setKeyPoints({{0, 0}, {10, 0}});
    EXPECT_EQ(even.step(UavState{0, 0, 0, 1.0, 0.0}, {}).candidates, 15u);
    setParameter(c, "w_samples", 6.0);
    DwaController six(c, free);
    six.setKeyPoints({{0, 0}, {10, 0}});
    EXPECT_EQ(six.step(UavState{0, 0, 0, 1.0, 0.0}, {}).candidates, 21u);
}

TEST(Config, EverySwitchIsSetByItsOwnNameFromTrueFalseOrZeroOne)
{
    const std::vector<std::pair<std::string, bool Config::*>> switches{
        {"danger_ranges", &Config::danger_ranges},         {"replan_advance", &Config::replan_advance},
        {"goal_approach", &Config::goal_approach},         {"safe_stop", &Config::safe_stop},
        {"evade_closing", &Config::evade_closing},         {"yield_to_movers", &Config::yield_to_movers},
        {"turn_speed_cap", &Config::turn_speed_cap},       {"least_bad_fallback", &Config::least_bad_fallback},
        {"safe_stop_movers", &Config::safe_stop_movers},   {"arrival_heading", &Config::arrival_heading}};
    for (const auto &[name, member] : switches)
    {
        Config c = makePreset("ea-dwa");
        ASSERT_TRUE(c.*member) << name << " is on in ea-dwa";
        setParameter(c, name, std::string("false"));
        EXPECT_FALSE(c.*member) << name;
        // Only the named switch changed.
        for (const auto &[other, otherMember] : switches)
        {
            if (other != name)
            {
                EXPECT_TRUE(c.*otherMember) << name << " also changed " << other;
            }
        }
        setParameter(c, name, std::string("1"));
        EXPECT_TRUE(c.*member) << name;
        setParameter(c, name, 0.0);
        EXPECT_FALSE(c.*member) << name;
        EXPECT_THROW(setParameter(c, name, std::string("yes")), bgonav::InputError) << name;
        EXPECT_THROW(setParameter(c, name, 2.0), bgonav::InputError) << name;
    }
    EXPECT_FALSE(makePreset("dwa").yield_to_movers);
    EXPECT_TRUE(makePreset("ea-dwa").yield_to_movers);
}

TEST(Config, AMisspeltParameterNamesTheClosestOneAndASwitchSaysWhatItTakes)
{
    auto messageOf = [](auto &&call) {
        try
        {
            call();
        }
        catch (const bgonav::InputError &e)
        {
            return std::string(e.what());
        }
        return std::string("<no throw>");
    };
    Config c = makePreset("ea-dwa");
    const std::string misspelt = messageOf([&] { setParameter(c, "yield_to_mover", std::string("0")); });
    EXPECT_NE(misspelt.find("did you mean 'yield_to_movers'?"), std::string::npos) << misspelt;
    const std::string numeric = messageOf([&] { setParameter(c, "max_sped", 1.0); });
    EXPECT_NE(numeric.find("did you mean 'max_speed'?"), std::string::npos) << numeric;
    const std::string word = messageOf([&] { setParameter(c, "yield_to_movers", std::string("maybe")); });
    EXPECT_NE(word.find("expected true or false (or 1 / 0), got 'maybe'"), std::string::npos) << word;
    EXPECT_TRUE(c.yield_to_movers);
    // A choice given as a number names the field and changes nothing.
    for (const char *choice : {"normalization", "angular_change_reference", "mover_prediction", "method"})
    {
        const std::string message = messageOf([&] { setParameter(c, choice, 1.0); });
        EXPECT_NE(message.find("expected one of its choices (a word), got the number 1"), std::string::npos)
            << choice << ": " << message;
    }
    EXPECT_EQ(c.normalization, makePreset("ea-dwa").normalization);
    EXPECT_EQ(c.method, Method::Dwa);
}

TEST(Config, SpaceTimeLayerIsOnInEaDwaOnlyAndItsKeysAreValidated)
{
    EXPECT_TRUE(makePreset("ea-dwa").spacetime_layer);
    EXPECT_FALSE(makePreset("dwa").spacetime_layer);
    EXPECT_FALSE(makePreset("apf").spacetime_layer);
    Config c = makePreset("ea-dwa");
    applyParameters(c, {{"spacetime_layer", "false"}, {"stop_dwell", "4"}, {"spacetime_replan", "0.5"}});
    EXPECT_FALSE(c.spacetime_layer);
    EXPECT_DOUBLE_EQ(c.stop_dwell, 4.0);
    EXPECT_DOUBLE_EQ(c.spacetime_replan, 0.5);
    EXPECT_THROW(setParameter(c, "stop_dwell", -1.0), bgonav::InputError);
    EXPECT_THROW(setParameter(c, "spacetime_step", 0.0), bgonav::InputError);
    EXPECT_THROW(setParameter(c, "spacetime_layer", "maybe"), bgonav::InputError);
    try
    {
        applyParameters(c, {{"spacetime_horizon", "1"}, {"spacetime_step", "2"}}, "x.yaml");
        FAIL() << "a forecast step longer than its horizon was accepted";
    }
    catch (const bgonav::InputError &e)
    {
        EXPECT_EQ(e.field(), "spacetime_step");
        EXPECT_NE(std::string(e.what()).find("x.yaml"), std::string::npos);
    }
    const std::vector<std::string> names = parameterNames();
    for (const char *key : {"stop_dwell", "spacetime_layer", "spacetime_cell", "spacetime_pad", "spacetime_horizon",
                            "spacetime_step", "spacetime_margin", "spacetime_replan", "spacetime_lookahead",
                            "spacetime_goal_hold", "spacetime_slack", "static_escape"})
        EXPECT_NE(std::find(names.begin(), names.end(), key), names.end()) << key;
}

TEST(Config, StaticEscapeIsOnInEaDwaOnly)
{
    EXPECT_TRUE(makePreset("ea-dwa").static_escape);
    EXPECT_FALSE(makePreset("dwa").static_escape);
    EXPECT_FALSE(makePreset("apf").static_escape);
    Config c = makePreset("ea-dwa");
    applyParameters(c, {{"static_escape", "false"}});
    EXPECT_FALSE(c.static_escape);
    EXPECT_THROW(setParameter(c, "static_escape", "sometimes"), bgonav::InputError);
}
