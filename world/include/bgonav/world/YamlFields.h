#pragma once

// The one reader of every YAML file of the project (scenarios, ROS maps): typed, validated access to fields, every
// failure an InputError naming the file and the full field path (e.g. "uav.radius", "boxes[3]"). A scenario is
// parsed once (loadYamlFile: size cap, duplicate keys, nesting); the world reads its keys (loadScenario) and hands
// the same YamlFields on to the harness, which reads the sections it owns (`sim`, `sensor`, `local`,
// `dynamic_obstacles`, the UAV's limits) through the same checks.

#include <cmath>
#include <initializer_list>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include "bgonav/world/TextFile.h"
#include "bgonav/world/Errors.h"

namespace bgonav
{
    /** \brief Throws InputError naming the second occurrence of a key repeated in one mapping (yaml-cpp keeps
        both and a lookup silently takes the first). Each node is visited once, also when aliases share it, so
        that nested aliases ("billion laughs") cost no more than the text. */
    inline void rejectDuplicateKeys(const std::string &file, const YAML::Node &node, const std::string &path,
                                    std::set<std::pair<int, int>> &visited)
    {
        if (!node.IsMap() && !node.IsSequence())
            return;
        if (!visited.insert({node.Mark().line, node.Mark().column}).second)
            return;
        if (node.IsSequence())
        {
            for (std::size_t i = 0; i < node.size(); ++i)
                rejectDuplicateKeys(file, node[i], path + "[" + std::to_string(i) + "]", visited);
            return;
        }
        std::set<std::string> keys;
        for (const auto &entry : node)
        {
            const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : std::string("<complex key>");
            const std::string field = path.empty() ? key : path + "." + key;
            if (!keys.insert(key).second)
                throw InputError(file, field,
                                 "duplicate key (line " + std::to_string(entry.first.Mark().line + 1) +
                                     "): each key may appear once in a mapping");
            rejectDuplicateKeys(file, entry.second, field, visited);
        }
    }

    /** \brief Parses file as YAML (a regular file of at most maxBytes); its top level must be a mapping, and no
        mapping may repeat a key. */
    inline YAML::Node loadYamlFile(const std::string &file, double maxBytes = InputLimits().maxFileBytes)
    {
        const std::string text = detail::readWholeFile(file, maxBytes);
        YAML::Node root;
        try
        {
            root = YAML::Load(text);
        }
        catch (const YAML::DeepRecursion &e)
        {
            throw InputError(file, "line " + std::to_string(e.mark.line + 1),
                             "malformed YAML: nested too deeply (yaml-cpp stops at a few hundred levels)");
        }
        catch (const YAML::Exception &e)
        {
            throw InputError(file, "line " + std::to_string(e.mark.line + 1), "malformed YAML: " + e.msg);
        }
        if (!root.IsMap())
            throw InputError(file, "", "expected a YAML mapping (key: value lines) at the top level");
        std::set<std::pair<int, int>> visited;
        rejectDuplicateKeys(file, root, "", visited);
        return root;
    }

    class YamlFields
    {
    public:
        YamlFields(std::string file, YAML::Node node, std::string prefix = "")
          : file_(std::move(file)), node_(std::move(node)), prefix_(std::move(prefix))
        {
        }

        const std::string &file() const { return file_; }
        std::string path(const std::string &key) const { return prefix_ + key; }
        bool has(const std::string &key) const { return bool(node_[key]) && !node_[key].IsNull(); }
        YAML::Node node(const std::string &key) const { return node_[key]; }

        [[noreturn]] void fail(const std::string &field, const std::string &message) const
        {
            throw InputError(file_, field, message);
        }

        double number(const YAML::Node &n, const std::string &field) const
        {
            if (!n.IsScalar())
                fail(field, "expected a number");
            double value = 0.0;
            try
            {
                value = n.as<double>();
            }
            catch (const YAML::Exception &)
            {
                fail(field, "expected a number, got '" + n.Scalar() + "'");
            }
            if (!std::isfinite(value))
                fail(field, "must be a finite number, got '" + n.Scalar() + "'");
            return value;
        }

        double positive(const YAML::Node &n, const std::string &field) const
        {
            const double v = number(n, field);
            if (!(v > 0.0))
                fail(field, "must be positive, got " + detail::formatNumber(v));
            return v;
        }

        double nonNegative(const YAML::Node &n, const std::string &field) const
        {
            const double v = number(n, field);
            if (v < 0.0)
                fail(field, "must not be negative, got " + detail::formatNumber(v));
            return v;
        }

        bool boolean(const YAML::Node &n, const std::string &field) const
        {
            bool b = false;
            if (!n.IsScalar() || !YAML::convert<bool>::decode(n, b))
                fail(field, "expected true or false");
            return b;
        }

        /** \brief The node as the user wrote it (a scalar's text, else its YAML), for messages. */
        static std::string text(const YAML::Node &n)
        {
            if (n.IsScalar())
                return n.Scalar();
            std::ostringstream s;
            s << n;
            return s.str();
        }

        double requiredNumber(const std::string &key) const
        {
            if (!has(key))
                fail(path(key), "missing (a number is required)");
            return number(node_[key], path(key));
        }

        double requiredPositive(const std::string &key) const
        {
            if (!has(key))
                fail(path(key), "missing (a number is required)");
            return positive(node_[key], path(key));
        }

        double optionalNonNegative(const std::string &key, double fallback) const
        {
            return has(key) ? nonNegative(node_[key], path(key)) : fallback;
        }

        double optionalPositive(const std::string &key, double fallback) const
        {
            return has(key) ? positive(node_[key], path(key)) : fallback;
        }

        double optionalNumberIn(const std::string &key, double fallback, double lo, double hi) const
        {
            if (!has(key))
                return fallback;
            const double v = number(node_[key], path(key));
            if (v < lo || v > hi)
                fail(path(key), "must lie in [" + detail::formatNumber(lo) + ", " + detail::formatNumber(hi) + "], got " +
                                    detail::formatNumber(v));
            return v;
        }

        /** \brief A list of numbers whose length is one of `sizes`. */
        std::vector<double> numbers(const YAML::Node &n, const std::string &field,
                                    std::initializer_list<std::size_t> sizes) const
        {
            std::string expected;
            for (std::size_t s : sizes)
                expected += (expected.empty() ? "" : " or ") + std::to_string(s);
            if (!n.IsSequence())
                fail(field, "expected a list of " + expected + " numbers");
            bool sizeOk = false;
            for (std::size_t s : sizes)
                sizeOk = sizeOk || n.size() == s;
            if (!sizeOk)
                fail(field, "expected a list of " + expected + " numbers, got " + std::to_string(n.size()));
            std::vector<double> values;
            for (std::size_t i = 0; i < n.size(); ++i)
                values.push_back(number(n[i], field + "[" + std::to_string(i) + "]"));
            return values;
        }

        std::vector<double> requiredNumbers(const std::string &key, std::initializer_list<std::size_t> sizes) const
        {
            if (!has(key))
                fail(path(key), "missing (a list of numbers is required)");
            return numbers(node_[key], path(key), sizes);
        }

        std::string requiredString(const std::string &key) const
        {
            if (!has(key))
                fail(path(key), "missing (a string is required)");
            const YAML::Node n = node_[key];
            if (!n.IsScalar() || n.Scalar().empty())
                fail(path(key), "expected a non-empty string");
            return n.Scalar();
        }

        std::string optionalString(const std::string &key, const std::string &fallback) const
        {
            return has(key) ? requiredString(key) : fallback;
        }

        /** \brief true/false, or 0/1 as map_server writes `negate`. */
        bool optionalFlag(const std::string &key, bool fallback) const
        {
            if (!has(key))
                return fallback;
            const YAML::Node n = node_[key];
            if (n.IsScalar())
            {
                const std::string &s = n.Scalar();
                if (s == "0")
                    return false;
                if (s == "1")
                    return true;
                bool b = false;
                if (YAML::convert<bool>::decode(n, b))
                    return b;
            }
            fail(path(key), "expected true/false or 0/1");
        }

        YamlFields child(const std::string &key) const
        {
            const YAML::Node n = node_[key];
            if (!n.IsMap())
                fail(path(key), "expected a mapping (key: value pairs)");
            return YamlFields(file_, n, path(key) + ".");
        }

        /** \brief Fails on the first key of this mapping that is not in `known` (requireKnownKey). */
        void rejectUnknownKeys(std::initializer_list<const char *> known) const
        {
            for (const auto &entry : node_)
                requireKnownKey(file_, path(entry.first.Scalar()), entry.first.Scalar(), known);
        }

    private:
        std::string file_;
        YAML::Node node_;
        std::string prefix_;
    };
}  // namespace bgonav
