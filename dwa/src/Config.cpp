#include "bgonav/dwa/Config.h"

#include <cmath>
#include <functional>
#include <map>
#include <sstream>

#include "bgonav/world/Errors.h"

namespace bgonav::dwa
{
    namespace
    {
        enum class Kind
        {
            NonNegative,  ///< limits, gains, weights: >= 0
            Positive,     ///< periods, strictly positive sizes
            Samples,      ///< integer >= 1
            Flag          ///< 0 or 1
        };

        struct Field
        {
            Kind kind;
            std::function<double &(Config &)> ref;
        };

        const std::map<std::string, Field> &fields()
        {
            static const std::map<std::string, Field> table = [] {
                std::map<std::string, Field> t;
                auto add = [&t](const char *name, Kind kind, double Config::*member) {
                    t[name] = Field{kind, [member](Config &c) -> double & { return c.*member; }};
                };
                add("radius", Kind::NonNegative, &Config::radius);
                add("max_speed", Kind::Positive, &Config::max_speed);
                add("max_yaw_rate", Kind::Positive, &Config::max_yaw_rate);
                add("max_accel", Kind::Positive, &Config::max_accel);
                add("max_yaw_accel", Kind::Positive, &Config::max_yaw_accel);
                add("brake_decel", Kind::NonNegative, &Config::brake_decel);
                add("collision_margin", Kind::NonNegative, &Config::collision_margin);
                add("dt", Kind::Positive, &Config::dt);
                add("horizon", Kind::Positive, &Config::horizon);
                add("sub_step", Kind::Positive, &Config::sub_step);
                add("heading_weight", Kind::NonNegative, &Config::heading_weight);
                add("clearance_weight", Kind::NonNegative, &Config::clearance_weight);
                add("velocity_weight", Kind::NonNegative, &Config::velocity_weight);
                add("angular_change_weight", Kind::NonNegative, &Config::angular_change_weight);
                add("a1", Kind::NonNegative, &Config::heading_weight);
                add("a2", Kind::NonNegative, &Config::clearance_weight);
                add("a3", Kind::NonNegative, &Config::velocity_weight);
                add("a4", Kind::NonNegative, &Config::angular_change_weight);
                add("clearance_cap", Kind::NonNegative, &Config::clearance_cap);
                add("heading_lookahead", Kind::NonNegative, &Config::heading_lookahead);
                add("mover_uncertainty", Kind::NonNegative, &Config::mover_uncertainty);
                add("stop_dwell", Kind::NonNegative, &Config::stop_dwell);
                add("spacetime_cell", Kind::NonNegative, &Config::spacetime_cell);
                add("spacetime_pad", Kind::NonNegative, &Config::spacetime_pad);
                add("spacetime_horizon", Kind::Positive, &Config::spacetime_horizon);
                add("spacetime_step", Kind::Positive, &Config::spacetime_step);
                add("spacetime_margin", Kind::NonNegative, &Config::spacetime_margin);
                add("spacetime_replan", Kind::Positive, &Config::spacetime_replan);
                add("spacetime_lookahead", Kind::Positive, &Config::spacetime_lookahead);
                add("spacetime_goal_hold", Kind::NonNegative, &Config::spacetime_goal_hold);
                add("spacetime_slack", Kind::NonNegative, &Config::spacetime_slack);
                add("r1", Kind::Positive, &Config::r1);
                add("r2", Kind::NonNegative, &Config::r2);
                add("reach_radius", Kind::Positive, &Config::reach_radius);
                add("goal_tolerance", Kind::Positive, &Config::goal_tolerance);
                add("pass_radius", Kind::NonNegative, &Config::pass_radius);
                add("keypoint_safety", Kind::NonNegative, &Config::keypoint_safety);
                add("keypoint_angle_tolerance", Kind::NonNegative, &Config::keypoint_angle_tolerance);
                add("keypoint_check_step", Kind::Positive, &Config::keypoint_check_step);
                add("apf_attractive_gain", Kind::Positive, &Config::apf_attractive_gain);
                add("apf_repulsive_gain", Kind::NonNegative, &Config::apf_repulsive_gain);
                add("apf_influence", Kind::Positive, &Config::apf_influence);
                add("apf_heading_gain", Kind::Positive, &Config::apf_heading_gain);
                return t;
            }();
            return table;
        }

        /** The on/off switches, set from 0 / 1 or false / true. */
        const std::map<std::string, bool Config::*> &flags()
        {
            static const std::map<std::string, bool Config::*> table{
                {"danger_ranges", &Config::danger_ranges},
                {"replan_advance", &Config::replan_advance},
                {"goal_approach", &Config::goal_approach},
                {"arrival_heading", &Config::arrival_heading},
                {"safe_stop", &Config::safe_stop},
                {"evade_closing", &Config::evade_closing},
                {"yield_to_movers", &Config::yield_to_movers},
                {"turn_speed_cap", &Config::turn_speed_cap},
                {"corner_speed_cap", &Config::corner_speed_cap},
                {"goal_arc_cap", &Config::goal_arc_cap},
                {"least_bad_fallback", &Config::least_bad_fallback},
                {"safe_stop_movers", &Config::safe_stop_movers},
                {"spacetime_layer", &Config::spacetime_layer},
                {"static_escape", &Config::static_escape}};
            return table;
        }

        std::string text(double v)
        {
            std::ostringstream s;
            s << v;
            return s.str();
        }

        void checkValue(const std::string &file, const std::string &name, Kind kind, double value)
        {
            if (!std::isfinite(value))
                throw InputError(file, name, "expected a finite number, got " + text(value));
            switch (kind)
            {
                case Kind::NonNegative:
                    if (value < 0.0)
                        throw InputError(file, name, "expected a value >= 0, got " + text(value));
                    break;
                case Kind::Positive:
                    if (value <= 0.0)
                        throw InputError(file, name, "expected a value > 0, got " + text(value));
                    break;
                case Kind::Samples:
                    if (value < 1.0 || value != std::floor(value) || value > 10000.0)
                        throw InputError(file, name, "expected a whole number of samples in [1, 10000], got " + text(value));
                    break;
                case Kind::Flag:
                    if (value != 0.0 && value != 1.0)
                        throw InputError(file, name, "expected 0 or 1 (false or true), got " + text(value));
                    break;
            }
        }

        /** One word a choice field accepts, and what it sets. */
        struct Choice
        {
            const char *text;
            std::function<void(Config &)> set;
        };

        /** The fields set by a word (window, normalization, ...), in the order parameterNames() lists them. */
        const std::vector<std::pair<std::string, std::vector<Choice>>> &choiceFields()
        {
            using Table = std::vector<std::pair<std::string, std::vector<Choice>>>;
            static const Table table = [] {
                Table t;
                auto add = [&t](const char *name, auto member, auto options) {
                    std::vector<Choice> list;
                    for (const auto &[text, value] : options)
                        list.push_back({text, [member, value = value](Config &c) { c.*member = value; }});
                    t.emplace_back(name, std::move(list));
                };
                using W = std::pair<const char *, WindowKind>;
                using N = std::pair<const char *, Normalization>;
                using A = std::pair<const char *, AngularReference>;
                using P = std::pair<const char *, MoverPrediction>;
                using M = std::pair<const char *, Method>;
                add("window", &Config::window, std::vector<W>{{"period", WindowKind::Period}, {"horizon", WindowKind::Horizon}});
                add("normalization", &Config::normalization,
                    std::vector<N>{{"minmax", Normalization::MinMax}, {"sum", Normalization::Sum}});
                add("angular_change_reference", &Config::angular_change_reference,
                    std::vector<A>{{"start", AngularReference::Start},
                                   {"path", AngularReference::Path},
                                   {"line_of_sight", AngularReference::LineOfSight}});
                add("mover_prediction", &Config::mover_prediction,
                    std::vector<P>{{"constant_velocity", MoverPrediction::ConstantVelocity},
                                   {"reversible", MoverPrediction::Reversible},
                                   {"track", MoverPrediction::Track}});
                add("method", &Config::method, std::vector<M>{{"dwa", Method::Dwa}, {"apf", Method::Apf}});
                return t;
            }();
            return table;
        }

        /** \brief Sets a choice field from its word (returns false when `name` is no choice field); a word that
            names none of the choices is an InputError listing them ("expected a, b or c"). */
        bool setChoice(Config &config, const std::string &name, const std::string &value)
        {
            for (const auto &[field, options] : choiceFields())
            {
                if (field != name)
                    continue;
                std::string expected;
                for (std::size_t i = 0; i < options.size(); ++i)
                {
                    if (value == options[i].text)
                    {
                        options[i].set(config);
                        return true;
                    }
                    expected += (i == 0 ? "" : i + 1 == options.size() ? " or " : ", ") + std::string(options[i].text);
                }
                throw InputError("", name, "expected " + expected + ", got '" + value + "'");
            }
            return false;
        }
    }  // namespace

    Config makePreset(const std::string &name)
    {
        Config c;  // the defaults are the ea-dwa preset with the thesis's T4 numbers
        c.preset = name;
        if (name == "ea-dwa")
            return c;
        if (name == "dwa")
        {
            c.window = WindowKind::Period;
            c.angular_change_weight = 0.0;
            c.danger_ranges = false;
            c.replan_advance = false;
            c.turn_speed_cap = false;
            c.corner_speed_cap = false;
            c.goal_arc_cap = false;
            c.heading_lookahead = 0.0;
            c.arrival_heading = false;
            c.least_bad_fallback = false;
            c.mover_uncertainty = 0.0;
            c.mover_prediction = MoverPrediction::ConstantVelocity;
            c.safe_stop_movers = false;
            c.yield_to_movers = false;
            c.spacetime_layer = false;
            c.static_escape = false;
            return c;
        }
        if (name == "apf")
        {
            c.method = Method::Apf;
            c.danger_ranges = false;
            c.replan_advance = false;
            c.angular_change_weight = 0.0;
            c.spacetime_layer = false;
            c.static_escape = false;
            return c;
        }
        throw InputError("", "local", "unknown local planner preset '" + name + "' (expected dwa, ea-dwa or apf)");
    }

    void setParameter(Config &config, const std::string &name, double value)
    {
        if (name == "v_samples" || name == "w_samples")
        {
            checkValue("", name, Kind::Samples, value);
            (name == "v_samples" ? config.v_samples : config.w_samples) = static_cast<int>(value);
            return;
        }
        if (const auto flag = flags().find(name); flag != flags().end())
        {
            checkValue("", name, Kind::Flag, value);
            config.*(flag->second) = value != 0.0;
            return;
        }
        if (name == "window")
        {
            checkValue("", name, Kind::Flag, value);
            config.window = value != 0.0 ? WindowKind::Horizon : WindowKind::Period;
            return;
        }
        const auto it = fields().find(name);
        if (it == fields().end())
        {
            requireKnownKey("", name, name, parameterNames());
            // Known, but neither a number nor a switch: one of the choices (normalization, method, ...).
            throw InputError("", name, "expected one of its choices (a word), got the number " + text(value));
        }
        checkValue("", name, it->second.kind, value);
        if (name == "r1" && value <= config.r2)
            throw InputError("", name, "expected r1 > r2 = " + text(config.r2) + ", got " + text(value));
        if (name == "r2" && value >= config.r1)
            throw InputError("", name, "expected r2 < r1 = " + text(config.r1) + ", got " + text(value));
        it->second.ref(config) = value;
    }

    void setParameter(Config &config, const std::string &name, const std::string &value)
    {
        if (setChoice(config, name, value))
            return;
        if (value == "true" || value == "false")
        {
            setParameter(config, name, value == "true" ? 1.0 : 0.0);
            return;
        }
        std::size_t used = 0;
        double number = 0.0;
        try
        {
            number = std::stod(value, &used);
        }
        catch (const std::exception &)
        {
            used = 0;
        }
        if (used == 0 || used != value.size())
        {
            requireKnownKey("", name, name, parameterNames());
            if (flags().count(name) != 0)
                throw InputError("", name, "expected true or false (or 1 / 0), got '" + value + "'");
            throw InputError("", name, "expected a number, got '" + value + "'");
        }
        setParameter(config, name, number);
    }

    std::vector<std::string> parameterNames()
    {
        std::vector<std::string> names;
        for (const auto &[name, options] : choiceFields())
            names.push_back(name);
        names.insert(names.end(), {"v_samples", "w_samples"});
        for (const auto &[name, member] : flags())
            names.push_back(name);
        for (const auto &[name, field] : fields())
            names.push_back(name);
        return names;
    }

    void validate(const Config &c, const std::string &file)
    {
        Config copy = c;
        for (const auto &[name, field] : fields())
            checkValue(file, name, field.kind, field.ref(copy));
        checkValue(file, "v_samples", Kind::Samples, c.v_samples);
        checkValue(file, "w_samples", Kind::Samples, c.w_samples);
        if (c.r2 >= c.r1)
            throw InputError(file, "r2", "expected r2 < r1 = " + text(c.r1) + ", got " + text(c.r2));
        if (c.sub_step > c.horizon)
            throw InputError(file, "sub_step", "expected sub_step <= horizon = " + text(c.horizon) + ", got " +
                                                   text(c.sub_step));
        if (c.horizon / c.sub_step > 100000.0)
            throw InputError(file, "sub_step", "more than 100000 rollout steps per horizon");
        if (c.collision_margin >= c.effectiveClearanceCap())
            throw InputError(file, "collision_margin", "expected collision_margin < the clearance cap (" +
                                                           text(c.effectiveClearanceCap()) + ")");
        if (c.spacetime_step > c.spacetime_horizon)
            throw InputError(file, "spacetime_step", "expected spacetime_step <= spacetime_horizon = " +
                                                         text(c.spacetime_horizon) + ", got " + text(c.spacetime_step));
        if (c.spacetime_horizon / c.spacetime_step > 5000.0)
            throw InputError(file, "spacetime_step", "more than 5000 forecast instants per spacetime_horizon");
        if (c.spacetime_cell > 0.0 && c.spacetime_cell < 0.05)
            throw InputError(file, "spacetime_cell", "expected 0 (automatic) or a cell of at least 0.05 m, got " +
                                                         text(c.spacetime_cell));
        if (c.dt > c.horizon)
            throw InputError(file, "dt", "expected dt <= horizon = " + text(c.horizon) + ", got " + text(c.dt));
    }
}  // namespace bgonav::dwa

namespace bgonav::dwa
{
    void applyParameters(Config &config, const std::vector<std::pair<std::string, std::string>> &values,
                         const std::string &file)
    {
        Config result = config;
        // Field-level checks first with the cross-field r1/r2 check suspended: set r1/r2 last, together.
        double r1 = result.r1, r2 = result.r2;
        for (const auto &[name, value] : values)
        {
            try
            {
                if (name == "r1" || name == "r2")
                {
                    Config probe;
                    probe.r1 = 1e300;
                    probe.r2 = 0.0;
                    setParameter(probe, name, value);
                    (name == "r1" ? r1 : r2) = name == "r1" ? probe.r1 : probe.r2;
                }
                else
                    setParameter(result, name, value);
            }
            catch (const InputError &e)
            {
                throw InputError(file, e.field(), e.reason());
            }
        }
        result.r1 = r1;
        result.r2 = r2;
        validate(result, file);
        config = result;
    }
}  // namespace bgonav::dwa
