#include "bgonav/harness/Progress.h"

#include <cmath>
#include <cstdio>
#include <iostream>

#include <unistd.h>

namespace bgonav
{
    Progress::Progress(std::string label, std::size_t total)
      : Progress(std::move(label), total, std::cerr, ::isatty(STDERR_FILENO) != 0)
    {
    }

    Progress::Progress(std::string label, std::size_t total, std::ostream &out, bool terminal)
      : label_(std::move(label)), total_(total), out_(out), terminal_(terminal), start_(Clock::now())
    {
    }

    Progress::~Progress() { finish(); }

    void Progress::advance(std::size_t n, const std::string &note)
    {
        done_ += n;
        if (!note.empty())
            note_ = note;
        draw(done_ >= total_);
    }

    void Progress::setNote(const std::string &note)
    {
        note_ = note;
        draw(false);
    }

    void Progress::clearLine()
    {
        if (active() && shown_)
            out_ << "\r\033[K" << std::flush;
        shown_ = false;
    }

    void Progress::finish()
    {
        clearLine();
        finished_ = true;
    }

    void Progress::draw(bool force)
    {
        if (!active())
            return;
        const auto now = Clock::now();
        // a line per fast item would make the loop wait for the terminal
        if (!force && shown_ && now - lastDraw_ < std::chrono::milliseconds(100))
            return;
        lastDraw_ = now;
        shown_ = true;
        const double elapsed = std::chrono::duration<double>(now - start_).count();
        out_ << "\r\033[K" << formatLine(label_, done_, total_, elapsed, note_) << std::flush;
    }

    std::string Progress::formatLine(const std::string &label, std::size_t done, std::size_t total,
                                     double elapsedSeconds, const std::string &note)
    {
        const double fraction = total ? double(done) / double(total) : 1.0;
        const double eta = done > 0 ? elapsedSeconds * double(total - std::min(done, total)) / double(done) : NAN;
        char counts[96];
        std::snprintf(counts, sizeof counts, "%zu/%zu (%.0f%%)", done, total, 100.0 * fraction);
        std::string line = label + "  " + counts + "  " + clock(elapsedSeconds) + " elapsed, ETA " + clock(eta);
        if (!note.empty())
            line += "  " + note;
        return line;
    }

    std::string Progress::clock(double seconds)
    {
        if (!std::isfinite(seconds) || seconds < 0)
            return "--:--";
        const long s = std::lround(seconds);
        char buffer[32];
        if (s >= 3600)
            std::snprintf(buffer, sizeof buffer, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
        else
            std::snprintf(buffer, sizeof buffer, "%02ld:%02ld", s / 60, s % 60);
        return buffer;
    }
}  // namespace bgonav
