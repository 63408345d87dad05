#include "bgonav/harness/SvgWriter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "bgonav/harness/OutputFile.h"
#include "bgonav/world/Errors.h"
#include "bgonav/world/Scenario.h"

namespace
{
    std::string number(double value)
    {
        char buffer[32];
        std::snprintf(buffer, sizeof buffer, "%.2f", value);
        return buffer;
    }

    std::string escapeXml(const std::string &text)
    {
        std::string out;
        out.reserve(text.size());
        for (char c : text)
        {
            switch (c)
            {
                case '&': out += "&amp;"; break;
                case '<': out += "&lt;"; break;
                case '>': out += "&gt;"; break;
                case '"': out += "&quot;"; break;
                case '\'': out += "&apos;"; break;
                default: out += c;
            }
        }
        return out;
    }
}  // namespace

bgonav::SvgWriter::SvgWriter(const Box &view, double widthPixels, double marginFraction)
{
    Eigen::Vector2d lo = view.min.head<2>();
    Eigen::Vector2d hi = view.max.head<2>();
    Eigen::Vector2d extent = (hi - lo).cwiseMax(Eigen::Vector2d(1e-9, 1e-9));
    const double margin = std::max(0.0, marginFraction) * extent.maxCoeff();
    viewMin_ = lo - Eigen::Vector2d(margin, margin);
    viewMax_ = hi + Eigen::Vector2d(margin, margin);
    extent = viewMax_ - viewMin_;
    width_ = widthPixels > 1.0 ? widthPixels : 800.0;
    scale_ = width_ / extent.x();
    height_ = extent.y() * scale_;
}

Eigen::Vector2d bgonav::SvgWriter::toPixels(const Eigen::Vector2d &p) const
{
    return {(p.x() - viewMin_.x()) * scale_, (viewMax_.y() - p.y()) * scale_};
}

std::string bgonav::SvgWriter::styleAttributes(const SvgStyle &style) const
{
    std::string out = " stroke=\"" + escapeXml(style.stroke) + "\" stroke-width=\"" + number(style.strokeWidth) +
                      "\" fill=\"" + escapeXml(style.fill) + "\"";
    if (style.opacity < 1.0)
        out += " opacity=\"" + number(style.opacity) + "\"";
    if (!style.dash.empty())
        out += " stroke-dasharray=\"" + escapeXml(style.dash) + "\"";
    return out;
}

void bgonav::SvgWriter::addBox(const Box &box, const SvgStyle &style, double cornerRadius)
{
    // The top-left corner in picture coordinates is (min.x, max.y) in the world.
    const Eigen::Vector2d topLeft = toPixels({box.min.x(), box.max.y()});
    const Eigen::Vector2d size = (box.max - box.min).head<2>() * scale_;
    body_ += "<rect x=\"" + number(topLeft.x()) + "\" y=\"" + number(topLeft.y()) + "\" width=\"" +
             number(size.x()) + "\" height=\"" + number(size.y()) + "\"";
    if (cornerRadius > 0.0)
        body_ += " rx=\"" + number(cornerRadius * scale_) + "\" ry=\"" + number(cornerRadius * scale_) + "\"";
    body_ += styleAttributes(style) + "/>\n";
}

void bgonav::SvgWriter::addPolyline(const std::vector<Eigen::Vector2d> &points, const SvgStyle &style)
{
    if (points.empty())
        return;
    std::string coordinates;
    for (const auto &p : points)
    {
        const Eigen::Vector2d q = toPixels(p);
        coordinates += number(q.x()) + "," + number(q.y()) + " ";
    }
    coordinates.pop_back();
    body_ += "<polyline points=\"" + coordinates + "\"" + styleAttributes(style) +
             " stroke-linejoin=\"round\" stroke-linecap=\"round\"/>\n";
}

void bgonav::SvgWriter::addPolyline(const std::vector<Eigen::Vector3d> &points, const SvgStyle &style)
{
    std::vector<Eigen::Vector2d> planar;
    planar.reserve(points.size());
    for (const auto &p : points)
        planar.push_back(p.head<2>());
    addPolyline(planar, style);
}

void bgonav::SvgWriter::addSegments(const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> &segments,
                                    const SvgStyle &style)
{
    if (segments.empty())
        return;
    std::string d;
    d.reserve(segments.size() * 32);
    for (const auto &segment : segments)
    {
        const Eigen::Vector2d a = toPixels(segment.first.head<2>());
        const Eigen::Vector2d b = toPixels(segment.second.head<2>());
        d += "M" + number(a.x()) + " " + number(a.y()) + "L" + number(b.x()) + " " + number(b.y());
    }
    body_ += "<path d=\"" + d + "\"" + styleAttributes(style) + "/>\n";
}

void bgonav::SvgWriter::addCircle(const Eigen::Vector2d &centre, double radiusMetres, const SvgStyle &style)
{
    addMarker(centre, radiusMetres * scale_, style);
}

void bgonav::SvgWriter::addMarker(const Eigen::Vector2d &centre, double radiusPixels, const SvgStyle &style)
{
    const Eigen::Vector2d c = toPixels(centre);
    body_ += "<circle cx=\"" + number(c.x()) + "\" cy=\"" + number(c.y()) + "\" r=\"" + number(radiusPixels) +
             "\"" + styleAttributes(style) + "/>\n";
}

void bgonav::SvgWriter::addText(const Eigen::Vector2d &position, const std::string &text, double fontPixels,
                                const std::string &colour)
{
    const Eigen::Vector2d p = toPixels(position);
    body_ += "<text x=\"" + number(p.x()) + "\" y=\"" + number(p.y()) + "\" font-family=\"sans-serif\" font-size=\"" +
             number(fontPixels) + "\" fill=\"" + escapeXml(colour) + "\">" + escapeXml(text) + "</text>\n";
}

std::string bgonav::scenarioCaptionName(const std::string &scenarioFile)
{
    return std::filesystem::path(scenarioFile).filename().string();
}

void bgonav::SvgWriter::addCaption(const std::string &text, double fontPixels)
{
    ++captions_;
    const double y = captions_ * (fontPixels + 3.0);
    body_ += "<text x=\"6\" y=\"" + number(y) + "\" font-family=\"sans-serif\" font-size=\"" + number(fontPixels) +
             "\" fill=\"black\">" + escapeXml(text) + "</text>\n";
}

std::string bgonav::SvgWriter::str() const
{
    std::ostringstream out;
    out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << number(width_) << "\" height=\""
        << number(height_) << "\" viewBox=\"0 0 " << number(width_) << " " << number(height_) << "\">\n"
        << "<rect x=\"0\" y=\"0\" width=\"" << number(width_) << "\" height=\"" << number(height_)
        << "\" fill=\"white\"/>\n"
        << body_ << "</svg>\n";
    return out.str();
}

void bgonav::SvgWriter::write(const std::string &file, const std::string &field) const
{
    writeOutputFile(file, str(), field);
}

namespace
{
    /** \brief A 3D world seen from above. Boxes that reach into the altitude band between start and goal (grown
        by the planning radius), where a level flight meets them, are dark; the others are light, lighter the
        lower their top, so a canopy above the band does not hide the trunks in it. Outlines would bury
        thousands of small boxes in ink, so there are none. */
    void drawTopView(bgonav::SvgWriter &svg, const bgonav::Scenario &scenario)
    {
        const double radius = scenario.planningRadius();
        const double bandLow = std::min(scenario.start.z(), scenario.goal.z()) - radius;
        const double bandHigh = std::max(scenario.start.z(), scenario.goal.z()) + radius;
        auto inBand = [&](const bgonav::Box &b) { return b.max.z() > bandLow && b.min.z() < bandHigh; };
        std::vector<const bgonav::Box *> order;
        order.reserve(scenario.boxes.size());
        for (const bgonav::Box &box : scenario.boxes)
            order.push_back(&box);
        std::stable_sort(order.begin(), order.end(), [&](const bgonav::Box *a, const bgonav::Box *b) {
            return std::make_pair(inBand(*a), a->max.z()) < std::make_pair(inBand(*b), b->max.z());
        });
        const double low = scenario.bounds.min.z(), span = std::max(1e-9, scenario.bounds.size().z());
        for (const bgonav::Box *box : order)
        {
            const double height = std::clamp((box->max.z() - low) / span, 0.0, 1.0);
            const int grey = inBand(*box) ? 64 : int(std::lround(235.0 - height * (235.0 - 170.0)));
            char colour[8];
            std::snprintf(colour, sizeof colour, "#%02x%02x%02x", grey, grey, grey);
            svg.addBox(*box, {"none", 0.0, colour});
        }
    }
}  // namespace

void bgonav::drawScenario(SvgWriter &svg, const Scenario &scenario, bool inflated)
{
    svg.addBox(scenario.bounds, {"#444444", 1.5, "none"});
    if (scenario.dimension == 3)
    {
        drawTopView(svg, scenario);
        return;
    }
    const double radius = scenario.planningRadius();
    if (inflated && radius > 0.0)
    {
        for (const Box &box : scenario.boxes)
        {
            Box grown = box;
            grown.min.array() -= radius;
            grown.max.array() += radius;
            svg.addBox(grown, {"#999999", 0.8, "none", 1.0, "3 2"}, radius);
        }
    }
    for (const Box &box : scenario.boxes)
        svg.addBox(box, {"#555555", 0.5, "#8c8c8c"});
}

void bgonav::drawStartGoal(SvgWriter &svg, const Eigen::Vector3d &start, const Eigen::Vector3d &goal)
{
    svg.addMarker(start.head<2>(), 5.0, {"black", 1.0, "#2ca02c"});
    svg.addMarker(goal.head<2>(), 5.0, {"black", 1.0, "#d62728"});
    const double offset = 7.0 / svg.pixelsPerMetre();
    svg.addText(start.head<2>() + Eigen::Vector2d(offset, offset), "start", 12.0, "#1a6e1a");
    svg.addText(goal.head<2>() + Eigen::Vector2d(offset, offset), "goal", 12.0, "#a01c1c");
}
