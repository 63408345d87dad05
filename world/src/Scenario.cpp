#include "bgonav/world/Scenario.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>

#include "bgonav/world/TextFile.h"
#include "bgonav/world/YamlFields.h"
#include "bgonav/world/Errors.h"
#include "bgonav/world/ScenarioReader.h"

namespace bgonav
{
    namespace
    {
        using detail::formatBox;
        using detail::formatNumber;

        std::string formatPoint(const Eigen::Vector3d &p, int dimension)
        {
            std::string s = "(" + formatNumber(p.x()) + ", " + formatNumber(p.y());
            if (dimension == 3)
                s += ", " + formatNumber(p.z());
            return s + ")";
        }

        /** \brief [min..., max...] as a box, every extent positive. */
        Box boxFromList(const YamlFields &f, const std::vector<double> &v, int dimension, const std::string &field)
        {
            Box b;
            for (int i = 0; i < dimension; ++i)
            {
                b.min[i] = v[i];
                b.max[i] = v[i + dimension];
                if (!(b.max[i] > b.min[i]))
                {
                    static const char *axes = "xyz";
                    std::string given;
                    for (double x : v)
                        given += (given.empty() ? "" : ", ") + formatNumber(x);
                    f.fail(field, std::string("size along ") + axes[i] + " must be positive (" + axes[i] +
                                      "max > " + axes[i] + "min), got [" + given + "]");
                }
            }
            return b;
        }

        double pointBoxDistance(const Eigen::Vector3d &p, const Box &b, int dimension)
        {
            double squared = 0.0;
            for (int i = 0; i < dimension; ++i)
            {
                const double d = std::max({0.0, b.min[i] - p[i], p[i] - b.max[i]});
                squared += d * d;
            }
            return std::sqrt(squared);
        }

        std::string requireFile(const YamlFields &f, const std::string &key, const InputLimits &limits)
        {
            const std::string path = detail::resolveRelative(f.file(), f.requiredString(key));
            try
            {
                detail::requireRegularFile(path, limits.maxFileBytes);
            }
            catch (const InputError &e)
            {
                f.fail(f.path(key), "cannot read '" + path + "': " + e.reason());
            }
            return path;
        }

        /** \brief `limits:` raises (or lowers) the bounds on the work one input may ask for (InputLimits). */
        InputLimits readLimits(const YamlFields &root)
        {
            InputLimits limits;
            if (!root.has("limits"))
                return limits;
            const YamlFields f = root.child("limits");
            f.rejectUnknownKeys({"max_cells", "max_steps", "max_boxes", "max_file_bytes", "max_turns_per_step"});
            limits.maxCells = f.optionalPositive("max_cells", limits.maxCells);
            limits.maxSteps = f.optionalPositive("max_steps", limits.maxSteps);
            limits.maxBoxes = f.optionalPositive("max_boxes", limits.maxBoxes);
            limits.maxFileBytes = f.optionalPositive("max_file_bytes", limits.maxFileBytes);
            limits.maxTurnsPerStep = f.optionalPositive("max_turns_per_step", limits.maxTurnsPerStep);
            return limits;
        }

        /** \brief Coordinates within +-kMaxCoordinate and extents of at least kMinLength, so that no distance the
            planners compute overflows or underflows. */
        void checkBoundsRange(const YamlFields &f, const Box &b, int dimension, const std::string &field)
        {
            for (int i = 0; i < dimension; ++i)
            {
                if (!(std::abs(b.min[i]) <= kMaxCoordinate && std::abs(b.max[i]) <= kMaxCoordinate))
                    f.fail(field, "coordinates must lie within +-" + formatNumber(kMaxCoordinate) + " m, got " +
                                      formatBox(b, dimension));
                if (!(b.max[i] - b.min[i] >= kMinLength))
                    f.fail(field, "every extent must be at least " + formatNumber(kMinLength) + " m, got " +
                                      formatBox(b, dimension));
            }
        }

        void readMap(const YamlFields &root, Scenario &s)
        {
            const YamlFields map = root.child("map");
            map.rejectUnknownKeys({"ros", "movingai", "warframe", "octomap", "cell_size"});
            const char *formats[] = {"ros", "movingai", "warframe", "octomap"};
            const int given = int(std::count_if(std::begin(formats), std::end(formats),
                                                [&](const char *k) { return map.has(k); }));
            if (given != 1)
                map.fail("map", "expected exactly one of 'ros: FILE.yaml', 'movingai: FILE.map' (2D), "
                                "'warframe: FILE.3dmap' or 'octomap: FILE.bt' (3D)");
            auto cellSize = [&] {
                const std::string field = map.has("cell_size") ? map.path("cell_size") : "cell_size";
                const double c = map.optionalPositive("cell_size", root.optionalPositive("cell_size", 1.0));
                detail::requireCellSize(root.file(), field, c);
                return c;
            };
            const InputLimits &limits = s.limits;
            if (map.has("ros"))
            {
                s.mapFile = requireFile(map, "ros", limits);
                s.grid = loadRosMap(s.mapFile, limits);
            }
            else if (map.has("movingai"))
            {
                const double c = cellSize();
                s.mapFile = requireFile(map, "movingai", limits);
                s.grid = loadMovingAiMap(s.mapFile, c, limits);
            }
            else if (map.has("warframe"))
            {
                const double c = cellSize();
                s.mapFile = requireFile(map, "warframe", limits);
                s.voxels = loadWarframeMap(s.mapFile, c, limits);
            }
            else
            {
                if (map.has("cell_size"))
                    map.fail(map.path("cell_size"), "an OctoMap sets its own resolution; remove cell_size");
                s.mapFile = requireFile(map, "octomap", limits);
                s.voxels = loadOctoMap(s.mapFile, limits);
            }
            if (s.grid)
            {
                s.cellSize = s.grid->resolution;
                s.boxes = mergeOccupiedCells(*s.grid);
            }
            else
            {
                s.dimension = 3;
                s.cellSize = s.voxels->resolution;
                s.boxes = mergeOccupiedVoxels(*s.voxels);
            }
        }

        void readPose(const YamlFields &f, const std::string &key, int dimension, Eigen::Vector3d &position,
                      std::optional<double> &heading)
        {
            const std::vector<double> v =
                dimension == 2 ? f.requiredNumbers(key, {2, 3}) : f.requiredNumbers(key, {3, 4});
            position = Eigen::Vector3d::Zero();
            for (int i = 0; i < dimension; ++i)
                position[i] = v[i];
            if (int(v.size()) > dimension)
                heading = v[dimension];
        }

        void checkPlaceable(const YamlFields &f, const std::string &key, const Scenario &s, const World &world)
        {
            const Eigen::Vector3d &p = key == "start" ? s.start : s.goal;
            if (!world.inBounds(p))
                f.fail(key, formatPoint(p, s.dimension) + " lies outside the bounds " +
                                formatBox(s.bounds, s.dimension));
            const double radius = s.planningRadius();
            if (world.isFree(p, radius))
                return;
            for (std::size_t i = 0; i < s.boxes.size(); ++i)
            {
                const double d = pointBoxDistance(p, s.boxes[i], s.dimension);
                if (d <= radius)
                    f.fail(key, formatPoint(p, s.dimension) + " is inside the inflated obstacle " +
                                    formatBox(s.boxes[i], s.dimension) + " (distance " + formatNumber(d) +
                                    " m <= planning radius " + formatNumber(radius) + " m = uav.radius " +
                                    formatNumber(s.uavRadius) + " + inflation " + formatNumber(s.inflation) + ")");
            }
            f.fail(key, formatPoint(p, s.dimension) + " is inside an obstacle inflated by the planning radius " +
                            formatNumber(radius) + " m");
        }
    }  // namespace

    World Scenario::makeWorld() const { return World(dimension, bounds, boxes); }

    std::vector<std::string> Scenario::inputFiles() const
    {
        std::vector<std::string> files;
        for (const std::string &f : {file, mapFile, grid ? grid->imageFile : std::string()})
            if (!f.empty())
                files.push_back(f);
        return files;
    }

    Scenario loadScenario(const std::string &file) { return loadScenario(YamlFields(file, loadYamlFile(file))); }

    Scenario loadScenario(const YamlFields &root)
    {
        const std::string &file = root.file();
        // One format for every tool: the world's keys and the sections the planners and the simulation read.
        // A misspelt key would otherwise fall back to a default without a word.
        root.rejectUnknownKeys({"bounds", "boxes", "map", "cell_size", "inflation", "uav", "start", "goal", "planner",
                                "local", "sensor", "sim", "dynamic_obstacles", "limits"});
        if (root.has("uav"))
            root.child("uav").rejectUnknownKeys(
                {"radius", "max_speed", "max_yaw_rate", "max_accel", "max_yaw_accel", "brake_decel"});
        Scenario s;
        s.file = file;
        s.limits = readLimits(root);

        const bool hasMap = root.has("map");
        if (hasMap)
            readMap(root, s);

        if (root.has("bounds"))
        {
            const std::vector<double> v = !hasMap          ? root.requiredNumbers("bounds", {4, 6})
                                          : s.dimension == 3 ? root.requiredNumbers("bounds", {6})
                                                             : root.requiredNumbers("bounds", {4});
            s.dimension = v.size() == 4 ? 2 : 3;
            s.bounds = boxFromList(root, v, s.dimension, "bounds");
            checkBoundsRange(root, s.bounds, s.dimension, "bounds");
        }
        else if (hasMap)
            s.bounds = s.grid ? s.grid->bounds() : s.voxels->bounds();
        else
            root.fail("bounds", "missing (a list [xmin, ymin, xmax, ymax] or 6 numbers for 3D is required)");

        if (root.has("boxes"))
        {
            const YAML::Node list = root.node("boxes");
            if (!list.IsSequence())
                root.fail("boxes", "expected a list of boxes, each [xmin, ymin, xmax, ymax]" +
                                       std::string(s.dimension == 3 ? " with 6 numbers" : ""));
            requireWithinLimit(file, "boxes", "boxes listed", double(list.size()), s.limits.maxBoxes, "max_boxes");
            for (std::size_t i = 0; i < list.size(); ++i)
            {
                const std::string field = "boxes[" + std::to_string(i) + "]";
                const std::vector<double> v = root.numbers(list[i], field, {std::size_t(2 * s.dimension)});
                s.boxes.push_back(boxFromList(root, v, s.dimension, field));
                checkBoundsRange(root, s.boxes.back(), s.dimension, field);
            }
        }

        if (!hasMap)
        {
            s.cellSize = root.optionalPositive("cell_size", 1.0);
            detail::requireCellSize(file, "cell_size", s.cellSize);
        }
        if (root.has("uav"))
            s.uavRadius = root.child("uav").optionalNonNegative("radius", s.uavRadius);
        s.inflation = root.optionalNonNegative("inflation", s.cellSize);

        readPose(root, "start", s.dimension, s.start, s.startHeading);
        readPose(root, "goal", s.dimension, s.goal, s.goalHeading);

        World world = [&] {
            try
            {
                return s.makeWorld();
            }
            catch (const InputError &e)
            {
                throw InputError(file, e.field(), e.reason());
            }
        }();
        checkPlaceable(root, "start", s, world);
        checkPlaceable(root, "goal", s, world);
        return s;
    }
}  // namespace bgonav
