#include "bgonav/harness/SvgPlot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "bgonav/harness/OutputFile.h"

namespace bgonav
{
    namespace
    {
        constexpr double kWidth = 640.0, kHeight = 360.0;
        constexpr double kLeft = 70.0, kRight = 20.0, kTop = 46.0, kBottom = 64.0;
        const std::vector<std::string> kPalette = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                                   "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

        std::string num(double value, int decimals = 1)
        {
            char buffer[64];
            std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
            return buffer;
        }

        std::string escape(const std::string &text)
        {
            std::string out;
            for (char c : text)
                out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : c == '"' ? "&quot;" : std::string(1, c);
            return out;
        }

        /** The tick label of value: as few decimals as the step between ticks needs. */
        std::string tickText(double value, double step)
        {
            const int decimals = step >= 1.0 ? 0 : int(std::ceil(-std::log10(step) - 1e-9));
            char buffer[64];
            std::snprintf(buffer, sizeof buffer, "%.*f", std::min(decimals, 6), value);
            return buffer;
        }

        /** Round ticks (1, 2, 5 times a power of ten) covering [low, high], about five of them; on a log axis
            (decades) whole powers of ten only. */
        std::vector<double> niceTicks(double low, double high, double &step, bool decades = false)
        {
            const double raw = (high - low) / 5.0;
            const double power = std::pow(10.0, std::floor(std::log10(raw)));
            step = power;
            for (double m : {1.0, 2.0, 5.0, 10.0})
                if (m * power >= raw)
                {
                    step = m * power;
                    break;
                }
            if (decades)
                step = std::max(1.0, std::ceil(raw));
            std::vector<double> ticks;
            for (double t = std::ceil(low / step - 1e-9) * step; t <= high + 1e-9 * step; t += step)
                ticks.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
            return ticks;
        }

        double quantile(const std::vector<double> &sorted, double q)
        {
            const double at = q * double(sorted.size() - 1);
            const std::size_t i = std::size_t(std::floor(at));
            const double f = at - double(i);
            return i + 1 < sorted.size() ? sorted[i] * (1.0 - f) + sorted[i + 1] * f : sorted[i];
        }
    }  // namespace

    BoxStats boxStats(std::vector<double> values)
    {
        values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
                     values.end());
        std::sort(values.begin(), values.end());
        BoxStats s;
        s.n = values.size();
        if (values.empty())
            return s;
        s.q1 = quantile(values, 0.25);
        s.median = quantile(values, 0.5);
        s.q3 = quantile(values, 0.75);
        const double reach = 1.5 * (s.q3 - s.q1);
        s.whiskerLow = s.q1;
        s.whiskerHigh = s.q3;
        for (double v : values)
        {
            if (v < s.q1 - reach || v > s.q3 + reach)
                s.outliers.push_back(v);
            else
            {
                s.whiskerLow = std::min(s.whiskerLow, v);
                s.whiskerHigh = std::max(s.whiskerHigh, v);
            }
        }
        return s;
    }

    SvgPlot::SvgPlot(std::string title, std::string yLabel) : title_(std::move(title)), yLabel_(std::move(yLabel)) {}

    void SvgPlot::setKind(Kind kind)
    {
        if (kind_ != Kind::None && kind_ != kind)
            throw std::logic_error("SvgPlot '" + title_ + "': one kind of item per chart");
        kind_ = kind;
    }

    void SvgPlot::addBox(const std::string &category, const std::vector<double> &values)
    {
        setKind(Kind::Box);
        items_.push_back({category, values, {}, ""});
    }

    void SvgPlot::addBar(const std::string &category, double value, const std::string &annotation)
    {
        setKind(Kind::Bar);
        items_.push_back({category, {value}, {}, annotation});
    }

    void SvgPlot::addLine(const std::string &name, const std::vector<std::pair<double, double>> &points)
    {
        setKind(Kind::Line);
        items_.push_back({name, {}, points, ""});
    }

    void SvgPlot::setYRange(double low, double high)
    {
        fixedRange_ = true;
        yLow_ = low;
        yHigh_ = high;
    }

    /** Where data goes on the picture: y (and for lines x) ranges on the axis (log10 of the values on a log axis). */
    struct SvgPlot::Frame
    {
        bool logX{false}, logY{false};
        double lo{0.0}, hi{1.0};      ///< y range of the values
        double aLo{0.0}, aHi{1.0};    ///< y range on the axis, padded
        double xLo{0.0}, xHi{1.0};    ///< x range on the axis
        double plotW{kWidth - kLeft - kRight}, plotH{kHeight - kTop - kBottom};
        double slot{1.0};             ///< width per category (boxes, bars)

        bool usable(double v) const { return std::isfinite(v) && (!logY || v > 0.0); }
        bool usableX(double x) const { return std::isfinite(x) && (!logX || x > 0.0); }
        double axisX(double x) const { return logX ? std::log10(x) : x; }
        double axisY(double v) const { return logY ? std::log10(v) : v; }
        double Y(double v) const { return kTop + plotH * (aHi - axisY(v)) / (aHi - aLo); }
        double X(double x) const { return kLeft + plotW * (axisX(x) - xLo) / (xHi - xLo); }
        double slotX(std::size_t i) const { return kLeft + slot * (double(i) + 0.5); }
    };

    SvgPlot::Frame SvgPlot::frame() const
    {
        Frame f;
        f.logX = logX_;
        f.logY = logY_;
        // y over every usable value, x over the lines' points
        double lo = std::numeric_limits<double>::infinity(), hi = -lo, xLo = lo, xHi = -lo;
        for (const Item &item : items_)
        {
            for (double v : item.values)
                if (f.usable(v))
                    lo = std::min(lo, v), hi = std::max(hi, v);
            for (const auto &p : item.points)
                if (f.usable(p.second) && f.usableX(p.first))
                    lo = std::min(lo, p.second), hi = std::max(hi, p.second), xLo = std::min(xLo, f.axisX(p.first)),
                    xHi = std::max(xHi, f.axisX(p.first));
        }
        if (fixedRange_)
            lo = yLow_, hi = yHigh_;
        if (!std::isfinite(lo))
            lo = logY_ ? 1.0 : 0.0, hi = lo + 1.0;
        if (kind_ == Kind::Bar && !logY_)
            lo = std::min(lo, 0.0);
        f.lo = lo;
        f.hi = hi;
        f.aLo = f.axisY(lo);
        f.aHi = f.axisY(hi);
        if (f.aHi - f.aLo < 1e-12)
            f.aLo -= 0.5, f.aHi += 0.5;
        if (!fixedRange_)
        {
            const double pad = 0.05 * (f.aHi - f.aLo);
            f.aHi += pad;
            f.aLo = (kind_ == Kind::Bar && lo == 0.0 && !logY_) ? 0.0 : f.aLo - pad;
        }
        if (!std::isfinite(xLo) || xHi - xLo < 1e-12)
            xLo = std::isfinite(xLo) ? xLo - 0.5 : 0.0, xHi = xLo + 1.0;
        f.xLo = xLo;
        f.xHi = xHi;
        f.slot = items_.empty() ? f.plotW : f.plotW / double(items_.size());
        return f;
    }

    void SvgPlot::drawAxes(std::ostream &s, const Frame &f) const
    {
        s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth << "\" height=\"" << kHeight
          << "\" viewBox=\"0 0 " << kWidth << " " << kHeight << "\" font-family=\"sans-serif\" font-size=\"11\">\n"
          << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
          << "<text x=\"" << kWidth / 2 << "\" y=\"20\" text-anchor=\"middle\" font-size=\"14\">" << escape(title_)
          << "</text>\n";
        double step = 1.0;
        for (double t : niceTicks(f.aLo, f.aHi, step, logY_))
        {
            const double y = kTop + f.plotH * (f.aHi - t) / (f.aHi - f.aLo);
            const std::string label = logY_ ? tickText(std::pow(10.0, t), std::min(1.0, std::pow(10.0, t)))
                                            : tickText(t, step);
            s << "<line x1=\"" << kLeft << "\" x2=\"" << kLeft + f.plotW << "\" y1=\"" << num(y) << "\" y2=\""
              << num(y) << "\" stroke=\"#e0e0e0\"/><text x=\"" << kLeft - 6 << "\" y=\"" << num(y + 4)
              << "\" text-anchor=\"end\">" << label << "</text>\n";
        }
        s << "<text transform=\"translate(16," << kTop + f.plotH / 2 << ") rotate(-90)\" text-anchor=\"middle\">"
          << escape(yLabel_) << (logY_ ? " (log scale)" : "") << "</text>\n";
        s << "<rect x=\"" << kLeft << "\" y=\"" << kTop << "\" width=\"" << f.plotW << "\" height=\"" << f.plotH
          << "\" fill=\"none\" stroke=\"#444\"/>\n";
        if (kind_ == Kind::Line)
        {
            double xStep = 1.0;
            for (double t : niceTicks(f.xLo, f.xHi, xStep, logX_))
            {
                const double x = kLeft + f.plotW * (t - f.xLo) / (f.xHi - f.xLo);
                const std::string label = logX_ ? tickText(std::pow(10.0, t), std::min(1.0, std::pow(10.0, t)))
                                                : tickText(t, xStep);
                s << "<text x=\"" << num(x) << "\" y=\"" << kTop + f.plotH + 16 << "\" text-anchor=\"middle\">"
                  << label << "</text>\n";
            }
        }
        if (!xLabel_.empty())
            s << "<text x=\"" << kLeft + f.plotW / 2 << "\" y=\"" << kHeight - 8 << "\" text-anchor=\"middle\">"
              << escape(xLabel_) << (logX_ ? " (log scale)" : "") << "</text>\n";
    }

    void SvgPlot::drawBox(std::ostream &s, const Frame &f, const Item &item, std::size_t i) const
    {
        const double cx = f.slotX(i), half = std::min(30.0, f.slot * 0.3);
        std::vector<double> kept;
        for (double v : item.values)
            if (f.usable(v))
                kept.push_back(v);
        const BoxStats b = boxStats(kept);
        if (b.n == 0)
        {
            s << "<text x=\"" << num(cx) << "\" y=\"" << kTop + f.plotH / 2 << "\" text-anchor=\"middle\" "
              << "fill=\"#888\">no data</text>\n";
            return;
        }
        s << "<g class=\"box\" data-n=\"" << b.n << "\" data-median=\"" << b.median << "\">"
          << "<line x1=\"" << num(cx) << "\" x2=\"" << num(cx) << "\" y1=\"" << num(f.Y(b.whiskerLow))
          << "\" y2=\"" << num(f.Y(b.whiskerHigh)) << "\" stroke=\"#333\"/>"
          << "<rect x=\"" << num(cx - half) << "\" y=\"" << num(f.Y(b.q3)) << "\" width=\"" << num(2 * half)
          << "\" height=\"" << num(std::max(0.5, f.Y(b.q1) - f.Y(b.q3))) << "\" fill=\"" << kPalette[i % kPalette.size()]
          << "\" fill-opacity=\"0.5\" stroke=\"#333\"/>"
          << "<line x1=\"" << num(cx - half) << "\" x2=\"" << num(cx + half) << "\" y1=\"" << num(f.Y(b.median))
          << "\" y2=\"" << num(f.Y(b.median)) << "\" stroke=\"#d62728\" stroke-width=\"2\"/>";
        for (double w : {b.whiskerLow, b.whiskerHigh})
            s << "<line x1=\"" << num(cx - half / 2) << "\" x2=\"" << num(cx + half / 2) << "\" y1=\"" << num(f.Y(w))
              << "\" y2=\"" << num(f.Y(w)) << "\" stroke=\"#333\"/>";
        for (double o : b.outliers)
            s << "<circle cx=\"" << num(cx) << "\" cy=\"" << num(f.Y(o)) << "\" r=\"2.5\" fill=\"none\" stroke=\"#333\"/>";
        s << "</g><text x=\"" << num(cx) << "\" y=\"" << kTop + f.plotH + 30 << "\" text-anchor=\"middle\" "
          << "fill=\"#666\">n=" << b.n << "</text>\n";
    }

    void SvgPlot::drawBar(std::ostream &s, const Frame &f, const Item &item, std::size_t i) const
    {
        const double cx = f.slotX(i), half = std::min(30.0, f.slot * 0.3);
        // bars grow from 0 (from the smallest value on a log axis, which has no 0)
        const double v = item.values.front(), base = f.Y(logY_ ? f.lo : 0.0), top = f.Y(v);
        s << "<rect class=\"bar\" data-value=\"" << v << "\" x=\"" << num(cx - half) << "\" y=\""
          << num(std::min(top, base)) << "\" width=\"" << num(2 * half) << "\" height=\"" << num(std::abs(base - top))
          << "\" fill=\"" << kPalette[i % kPalette.size()] << "\"/>";
        if (!item.annotation.empty())
            s << "<text x=\"" << num(cx) << "\" y=\"" << num(std::min(top, base) - 4) << "\" text-anchor=\"middle\">"
              << escape(item.annotation) << "</text>";
        s << "\n";
    }

    void SvgPlot::drawLine(std::ostream &s, const Frame &f, const Item &item, std::size_t i) const
    {
        const std::string &colour = kPalette[i % kPalette.size()];
        s << "<polyline class=\"line\" fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"1.8\" points=\"";
        for (const auto &p : item.points)
            if (f.usable(p.second) && f.usableX(p.first))
                s << num(f.X(p.first)) << "," << num(f.Y(std::clamp(p.second, f.lo, f.hi))) << " ";
        s << "\"/>\n";
        const double ly = kTop + 14.0 + 14.0 * double(i);
        s << "<line x1=\"" << kLeft + 10 << "\" x2=\"" << kLeft + 30 << "\" y1=\"" << ly - 4 << "\" y2=\"" << ly - 4
          << "\" stroke=\"" << colour << "\" stroke-width=\"2\"/><text x=\"" << kLeft + 36 << "\" y=\"" << ly << "\">"
          << escape(item.name) << "</text>\n";
    }

    std::string SvgPlot::svg() const
    {
        const Frame f = frame();
        std::ostringstream s;
        drawAxes(s, f);
        for (std::size_t i = 0; i < items_.size(); ++i)
        {
            const Item &item = items_[i];
            if (kind_ != Kind::Line)
                s << "<text x=\"" << num(f.slotX(i)) << "\" y=\"" << kTop + f.plotH + 16
                  << "\" text-anchor=\"middle\">" << escape(item.name) << "</text>\n";
            if (kind_ == Kind::Box)
                drawBox(s, f, item, i);
            else if (kind_ == Kind::Bar)
                drawBar(s, f, item, i);
            else
                drawLine(s, f, item, i);
        }
        s << "</svg>\n";
        return s.str();
    }

    void SvgPlot::write(const std::string &file) const { writeOutputFile(file, svg(), "SVG plot"); }
}  // namespace bgonav
