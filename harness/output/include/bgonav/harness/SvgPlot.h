#pragma once

#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

namespace bgonav
{
    /** \brief Five-number summary of a box plot as matplotlib (and so Planner Arena) draws it: quartiles by linear
        interpolation, whiskers at the most extreme values within 1.5 IQR of the box, the rest outliers. */
    struct BoxStats
    {
        std::size_t n{0};
        double q1{0.0}, median{0.0}, q3{0.0};
        double whiskerLow{0.0}, whiskerHigh{0.0};
        std::vector<double> outliers;
    };
    BoxStats boxStats(std::vector<double> values);

    /** \brief One chart as a standalone SVG: box plots or bars per category, or lines over a numeric x axis.
        The layout (axes, ticks at round values, category labels, legend) is computed from the data, so every
        figure of `bench`, `reproduce` and the benchmark programs is drawn by the same code.

        Use: `SvgPlot p("time per run", "s"); p.addBox("rrt", times); p.write("time.svg");`. One kind per chart:
        adding a box to a chart of bars is a std::logic_error. */
    class SvgPlot
    {
    public:
        SvgPlot(std::string title, std::string yLabel);

        /** \brief A box of values (NaN and infinity are left out; an empty box is drawn as "no data"). */
        void addBox(const std::string &category, const std::vector<double> &values);
        /** \brief A bar of height value, with `annotation` (e.g. "48/50") written above it. */
        void addBar(const std::string &category, double value, const std::string &annotation = "");
        /** \brief A line through (x, y) points, named in the legend. */
        void addLine(const std::string &name, const std::vector<std::pair<double, double>> &points);

        void setXLabel(const std::string &label) { xLabel_ = label; }
        /** \brief Fixed y range instead of one fitted to the data (e.g. [0, 1] for fractions). */
        void setYRange(double low, double high);
        /** \brief Logarithmic y axis (positive values only; others are left out). */
        void setLogY(bool logY) { logY_ = logY; }
        /** \brief Logarithmic x axis of a line chart (points with x <= 0 are left out). */
        void setLogX(bool logX) { logX_ = logX; }

        std::string svg() const;
        void write(const std::string &file) const;

    private:
        enum class Kind
        {
            None,
            Box,
            Bar,
            Line
        };
        struct Item
        {
            std::string name;
            std::vector<double> values;                     ///< box: the values; bar: {value}
            std::vector<std::pair<double, double>> points;  ///< line
            std::string annotation;
        };
        struct Frame;
        void setKind(Kind kind);
        Frame frame() const;
        void drawAxes(std::ostream &s, const Frame &f) const;
        void drawBox(std::ostream &s, const Frame &f, const Item &item, std::size_t i) const;
        void drawBar(std::ostream &s, const Frame &f, const Item &item, std::size_t i) const;
        void drawLine(std::ostream &s, const Frame &f, const Item &item, std::size_t i) const;

        std::string title_, yLabel_, xLabel_;
        Kind kind_{Kind::None};
        std::vector<Item> items_;
        bool fixedRange_{false}, logY_{false}, logX_{false};
        double yLow_{0.0}, yHigh_{1.0};
    };
}  // namespace bgonav
