#include "bgonav/harness/SvgPlot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "bgonav/harness/TextOutput.h"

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

    std::string SvgPlot::svg() const
    {
        // Data ranges: y over every finite value (positive ones on a log axis), x over the lines' points.
        auto usable = [&](double v) { return std::isfinite(v) && (!logY_ || v > 0.0); };
        auto usableX = [&](double x) { return std::isfinite(x) && (!logX_ || x > 0.0); };
        auto axisX = [&](double x) { return logX_ ? std::log10(x) : x; };
        double lo = std::numeric_limits<double>::infinity(), hi = -lo, xLo = lo, xHi = -lo;
        for (const Item &item : items_)
        {
            for (double v : item.values)
                if (usable(v))
                    lo = std::min(lo, v), hi = std::max(hi, v);
            for (const auto &p : item.points)
                if (usable(p.second) && usableX(p.first))
                    lo = std::min(lo, p.second), hi = std::max(hi, p.second), xLo = std::min(xLo, axisX(p.first)),
                    xHi = std::max(xHi, axisX(p.first));
        }
        if (fixedRange_)
            lo = yLow_, hi = yHigh_;
        if (!std::isfinite(lo))
            lo = logY_ ? 1.0 : 0.0, hi = lo + 1.0;
        if (kind_ == Kind::Bar && !logY_)
            lo = std::min(lo, 0.0);
        auto axis = [&](double v) { return logY_ ? std::log10(v) : v; };
        double aLo = axis(lo), aHi = axis(hi);
        if (aHi - aLo < 1e-12)
            aLo -= 0.5, aHi += 0.5;
        if (!fixedRange_)
        {
            const double pad = 0.05 * (aHi - aLo);
            aHi += pad;
            aLo = (kind_ == Kind::Bar && lo == 0.0 && !logY_) ? 0.0 : aLo - pad;
        }
        if (!std::isfinite(xLo) || xHi - xLo < 1e-12)
            xLo = std::isfinite(xLo) ? xLo - 0.5 : 0.0, xHi = xLo + 1.0;

        const double plotW = kWidth - kLeft - kRight, plotH = kHeight - kTop - kBottom;
        auto Y = [&](double v) { return kTop + plotH * (aHi - axis(v)) / (aHi - aLo); };
        auto X = [&](double x) { return kLeft + plotW * (axisX(x) - xLo) / (xHi - xLo); };  // xLo, xHi on the axis
        const double slot = items_.empty() ? plotW : plotW / double(items_.size());
        auto slotX = [&](std::size_t i) { return kLeft + slot * (double(i) + 0.5); };

        std::ostringstream s;
        s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth << "\" height=\"" << kHeight
          << "\" viewBox=\"0 0 " << kWidth << " " << kHeight << "\" font-family=\"sans-serif\" font-size=\"11\">\n"
          << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
          << "<text x=\"" << kWidth / 2 << "\" y=\"20\" text-anchor=\"middle\" font-size=\"14\">" << escape(title_)
          << "</text>\n";
        // y ticks and grid
        double step = 1.0;
        const std::vector<double> ticks = niceTicks(aLo, aHi, step, logY_);
        for (double t : ticks)
        {
            const double y = kTop + plotH * (aHi - t) / (aHi - aLo);
            const std::string label = logY_ ? tickText(std::pow(10.0, t), std::min(1.0, std::pow(10.0, t)))
                                            : tickText(t, step);
            s << "<line x1=\"" << kLeft << "\" x2=\"" << kLeft + plotW << "\" y1=\"" << num(y) << "\" y2=\"" << num(y)
              << "\" stroke=\"#e0e0e0\"/><text x=\"" << kLeft - 6 << "\" y=\"" << num(y + 4)
              << "\" text-anchor=\"end\">" << label << "</text>\n";
        }
        s << "<text transform=\"translate(16," << kTop + plotH / 2 << ") rotate(-90)\" text-anchor=\"middle\">"
          << escape(yLabel_) << (logY_ ? " (log scale)" : "") << "</text>\n";
        s << "<rect x=\"" << kLeft << "\" y=\"" << kTop << "\" width=\"" << plotW << "\" height=\"" << plotH
          << "\" fill=\"none\" stroke=\"#444\"/>\n";

        for (std::size_t i = 0; i < items_.size(); ++i)
        {
            const Item &item = items_[i];
            const std::string colour = kPalette[i % kPalette.size()];
            const double cx = slotX(i), half = std::min(30.0, slot * 0.3);
            if (kind_ != Kind::Line)
                s << "<text x=\"" << num(cx) << "\" y=\"" << kTop + plotH + 16 << "\" text-anchor=\"middle\">"
                  << escape(item.name) << "</text>\n";
            if (kind_ == Kind::Box)
            {
                std::vector<double> kept;
                for (double v : item.values)
                    if (usable(v))
                        kept.push_back(v);
                const BoxStats b = boxStats(kept);
                if (b.n == 0)
                {
                    s << "<text x=\"" << num(cx) << "\" y=\"" << kTop + plotH / 2 << "\" text-anchor=\"middle\" "
                      << "fill=\"#888\">no data</text>\n";
                    continue;
                }
                s << "<g class=\"box\" data-n=\"" << b.n << "\" data-median=\"" << b.median << "\">"
                  << "<line x1=\"" << num(cx) << "\" x2=\"" << num(cx) << "\" y1=\"" << num(Y(b.whiskerLow))
                  << "\" y2=\"" << num(Y(b.whiskerHigh)) << "\" stroke=\"#333\"/>"
                  << "<rect x=\"" << num(cx - half) << "\" y=\"" << num(Y(b.q3)) << "\" width=\"" << num(2 * half)
                  << "\" height=\"" << num(std::max(0.5, Y(b.q1) - Y(b.q3))) << "\" fill=\"" << colour
                  << "\" fill-opacity=\"0.5\" stroke=\"#333\"/>"
                  << "<line x1=\"" << num(cx - half) << "\" x2=\"" << num(cx + half) << "\" y1=\"" << num(Y(b.median))
                  << "\" y2=\"" << num(Y(b.median)) << "\" stroke=\"#d62728\" stroke-width=\"2\"/>";
                for (double w : {b.whiskerLow, b.whiskerHigh})
                    s << "<line x1=\"" << num(cx - half / 2) << "\" x2=\"" << num(cx + half / 2) << "\" y1=\""
                      << num(Y(w)) << "\" y2=\"" << num(Y(w)) << "\" stroke=\"#333\"/>";
                for (double o : b.outliers)
                    s << "<circle cx=\"" << num(cx) << "\" cy=\"" << num(Y(o))
                      << "\" r=\"2.5\" fill=\"none\" stroke=\"#333\"/>";
                s << "</g><text x=\"" << num(cx) << "\" y=\"" << kTop + plotH + 30
                  << "\" text-anchor=\"middle\" fill=\"#666\">n=" << b.n << "</text>\n";
            }
            else if (kind_ == Kind::Bar)
            {
                // bars grow from 0 (from the smallest value on a log axis, which has no 0)
                const double v = item.values.front(), base = Y(logY_ ? lo : 0.0);
                const double top = Y(v);
                s << "<rect class=\"bar\" data-value=\"" << v << "\" x=\"" << num(cx - half) << "\" y=\""
                  << num(std::min(top, base)) << "\" width=\"" << num(2 * half) << "\" height=\""
                  << num(std::abs(base - top)) << "\" fill=\"" << colour << "\"/>";
                if (!item.annotation.empty())
                    s << "<text x=\"" << num(cx) << "\" y=\"" << num(std::min(top, base) - 4)
                      << "\" text-anchor=\"middle\">" << escape(item.annotation) << "</text>";
                s << "\n";
            }
            else
            {
                s << "<polyline class=\"line\" fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"1.8\" points=\"";
                for (const auto &p : item.points)
                    if (usable(p.second) && usableX(p.first))
                        s << num(X(p.first)) << "," << num(Y(std::clamp(p.second, lo, hi))) << " ";
                s << "\"/>\n";
                const double ly = kTop + 14.0 + 14.0 * double(i);
                s << "<line x1=\"" << kLeft + 10 << "\" x2=\"" << kLeft + 30 << "\" y1=\"" << ly - 4 << "\" y2=\""
                  << ly - 4 << "\" stroke=\"" << colour << "\" stroke-width=\"2\"/><text x=\"" << kLeft + 36
                  << "\" y=\"" << ly << "\">" << escape(item.name) << "</text>\n";
            }
        }
        if (kind_ == Kind::Line)
        {
            double xStep = 1.0;
            for (double t : niceTicks(xLo, xHi, xStep, logX_))
            {
                const double x = kLeft + plotW * (t - xLo) / (xHi - xLo);
                const std::string label = logX_ ? tickText(std::pow(10.0, t), std::min(1.0, std::pow(10.0, t)))
                                                : tickText(t, xStep);
                s << "<text x=\"" << num(x) << "\" y=\"" << kTop + plotH + 16 << "\" text-anchor=\"middle\">"
                  << label << "</text>\n";
            }
        }
        if (!xLabel_.empty())
            s << "<text x=\"" << kLeft + plotW / 2 << "\" y=\"" << kHeight - 8 << "\" text-anchor=\"middle\">"
              << escape(xLabel_) << (logX_ ? " (log scale)" : "") << "</text>\n";
        s << "</svg>\n";
        return s.str();
    }

    void SvgPlot::write(const std::string &file) const { writeTextOutput(file, svg(), "SVG plot"); }
}  // namespace bgonav
