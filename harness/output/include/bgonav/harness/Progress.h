#pragma once

#include <chrono>
#include <cstddef>
#include <iosfwd>
#include <string>

namespace bgonav
{
    /** \brief A progress line for long loops: "label  done/total (pct)  elapsed, ETA", rewritten in place with '\r'.

        Only on a terminal: the default constructor draws when stderr is a TTY and is silent otherwise (a file, a
        pipe, a batch job's log), so logs never fill with progress. Redraws at most ten times a second (the last
        step always). Use: `Progress p("reproduce", n); for (...) { work(); p.advance(); } p.finish();`; call
        clearLine() before printing other lines to the terminal so that they do not mix with the progress line. */
    class Progress
    {
    public:
        Progress(std::string label, std::size_t total);
        /** \brief For tests and callers with their own stream: draws on `out` only when `terminal`. */
        Progress(std::string label, std::size_t total, std::ostream &out, bool terminal);
        ~Progress();

        Progress(const Progress &) = delete;
        Progress &operator=(const Progress &) = delete;

        /** \brief n more items done; note (e.g. the current item's name) is shown after the counts. */
        void advance(std::size_t n = 1, const std::string &note = "");
        /** \brief Shows note for the item now running without counting anything. */
        void setNote(const std::string &note);
        /** \brief Erases the progress line (the next draw brings it back). */
        void clearLine();
        /** \brief Erases the line for good. */
        void finish();

        bool active() const { return terminal_ && !finished_; }
        std::size_t done() const { return done_; }

        /** \brief The text of the line, e.g. "sim  3/10 (30%)  00:12 elapsed, ETA 00:28  run 3". The ETA assumes
            the remaining items take as long as the done ones on average ("--:--" before the first). */
        static std::string formatLine(const std::string &label, std::size_t done, std::size_t total,
                                      double elapsedSeconds, const std::string &note);
        /** \brief "mm:ss", "h:mm:ss" from 1 hour on, "--:--" for a negative or non-finite value. */
        static std::string clock(double seconds);

    private:
        void draw(bool force);

        using Clock = std::chrono::steady_clock;
        std::string label_;
        std::size_t total_;
        std::size_t done_{0};
        std::string note_;
        std::ostream &out_;
        bool terminal_;
        bool finished_{false};
        bool shown_{false};
        Clock::time_point start_;
        Clock::time_point lastDraw_{};
    };
}  // namespace bgonav
