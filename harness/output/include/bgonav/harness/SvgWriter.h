#pragma once

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "bgonav/world/Geometry.h"

namespace bgonav
{
    struct Scenario;

    /** \brief How a shape is drawn. Widths and sizes are in pixels of the picture, so a style looks the same on
        a 10 m and on a 500 m map. */
    struct SvgStyle
    {
        SvgStyle(std::string strokeColour = "black", double width = 1.0, std::string fillColour = "none",
                 double alpha = 1.0, std::string dashArray = "")
          : stroke(std::move(strokeColour))
          , strokeWidth(width)
          , fill(std::move(fillColour))
          , opacity(alpha)
          , dash(std::move(dashArray))
        {
        }

        std::string stroke;  ///< SVG colour, "none" for no outline
        double strokeWidth;
        std::string fill;  ///< SVG colour, "none" for an outline only
        double opacity;
        std::string dash;  ///< stroke-dasharray, e.g. "4 3"; empty for a solid line
    };

    /** \brief How a picture's caption names a scenario: its file name, without the folders, so that the
        picture reads the same wherever the repository or the scenario lives. */
    std::string scenarioCaptionName(const std::string &scenarioFile);

    /** \brief A small SVG canvas in world coordinates (metres, y up). Shapes are drawn in the order they are
        added. Only x and y of 3D points are used (a top view).

        \code
        SvgWriter svg(scenario.bounds);
        drawScenario(svg, scenario);
        svg.addPolyline(path, {"#1f77b4", 2.0});
        svg.write("plan.svg");
        \endcode */
    class SvgWriter
    {
    public:
        /** \brief view: the part of the world shown (usually the scenario bounds), widened by a margin of
            marginFraction of its larger side; the picture is widthPixels wide (height keeps the aspect). */
        explicit SvgWriter(const Box &view, double widthPixels = 800.0, double marginFraction = 0.03);

        /** \brief A rectangle; cornerRadius (metres) rounds the corners, e.g. for an inflated obstacle. */
        void addBox(const Box &box, const SvgStyle &style, double cornerRadius = 0.0);
        void addPolyline(const std::vector<Eigen::Vector2d> &points, const SvgStyle &style);
        void addPolyline(const std::vector<Eigen::Vector3d> &points, const SvgStyle &style);
        /** \brief Many unconnected segments as one SVG path (cheap for trees of thousands of edges). */
        void addSegments(const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> &segments,
                         const SvgStyle &style);
        /** \brief A circle of a radius in metres (e.g. an obstacle or the UAV's footprint). */
        void addCircle(const Eigen::Vector2d &centre, double radiusMetres, const SvgStyle &style);
        /** \brief A dot of a radius in pixels (a marker, e.g. start and goal), whatever the map's scale. */
        void addMarker(const Eigen::Vector2d &centre, double radiusPixels, const SvgStyle &style);
        /** \brief Text whose baseline starts at position (metres); XML special characters are escaped. */
        void addText(const Eigen::Vector2d &position, const std::string &text, double fontPixels = 12.0,
                     const std::string &colour = "black");
        /** \brief A caption line at the top left of the picture, below earlier captions. */
        void addCaption(const std::string &text, double fontPixels = 13.0);

        /** \brief Picture coordinates (pixels, y down) of a world point. */
        Eigen::Vector2d toPixels(const Eigen::Vector2d &p) const;
        double pixelsPerMetre() const { return scale_; }

        std::string str() const;
        /** \brief Writes str() to file through writeOutputFile (temporary file, then rename); throws InputError
            naming the file and `field` (the option that named it) when it cannot be written. */
        void write(const std::string &file, const std::string &field = "--svg") const;

    private:
        std::string styleAttributes(const SvgStyle &style) const;

        Eigen::Vector2d viewMin_;
        Eigen::Vector2d viewMax_;
        double scale_;
        double width_;
        double height_;
        int captions_{0};
        std::string body_;
    };

    /** \brief Draws a scenario's workspace bounds and obstacles, and, when inflated is true, each obstacle's
        outline grown by the planning radius (the region the centre of the UAV must avoid: a rectangle with
        rounded corners, which is exactly the box's Minkowski sum with a disc). A 3D scenario is drawn from above,
        without outlines: dark the boxes that reach into the altitude band between start and goal (grown by the
        planning radius), light the others (lighter the lower their top). */
    void drawScenario(SvgWriter &svg, const Scenario &scenario, bool inflated = true);

    /** \brief Start (green) and goal (red) markers with labels. */
    void drawStartGoal(SvgWriter &svg, const Eigen::Vector3d &start, const Eigen::Vector3d &goal);
}  // namespace bgonav
