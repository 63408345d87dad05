// Replays the fuzzers' seed corpora (tests/fuzz/corpus/<target>/) and every input a fuzzer found
// (tests/fuzz/regressions/<target>/) through the same entry points (FuzzInputs.h), in the normal build: each must
// end normally or with an InputError, so a parser bug a fuzzer once found stays fixed without a fuzzing build.
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "FuzzSimInputs.h"

namespace
{
    namespace fs = std::filesystem;
    using Entry = std::function<int(const std::uint8_t *, std::size_t)>;

    const std::map<std::string, Entry> &targets()
    {
        static const std::map<std::string, Entry> all{
            {"scenario", bgonav::fuzz::scenario},       {"rosMap", bgonav::fuzz::rosMap},
            {"movingAiMap", bgonav::fuzz::movingAiMap}, {"warframeMap", bgonav::fuzz::warframeMap},
            {"octoMap", bgonav::fuzz::octoMap},         {"simSections", bgonav::fuzz::simSections},
            {"movingAiProblems", bgonav::fuzz::movingAiProblems},
            {"warframeProblems", bgonav::fuzz::warframeProblems}};
        return all;
    }

    std::vector<fs::path> inputsOf(const std::string &kind, const std::string &target)
    {
        std::vector<fs::path> files;
        const fs::path folder = fs::path(BGONAV_SOURCE_DIR) / "tests" / "fuzz" / kind / target;
        if (fs::is_directory(folder))
            for (const auto &entry : fs::directory_iterator(folder))
                if (entry.is_regular_file())
                    files.push_back(entry.path());
        return files;
    }

    /** Every input of one kind, through its target; returns how many ran. */
    std::size_t replay(const std::string &kind)
    {
        std::size_t count = 0;
        for (const auto &[name, entry] : targets())
            for (const fs::path &file : inputsOf(kind, name))
            {
                SCOPED_TRACE(file.string());
                std::ifstream in(file, std::ios::binary);
                const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
                EXPECT_NO_THROW(entry(reinterpret_cast<const std::uint8_t *>(bytes.data()), bytes.size()));
                ++count;
            }
        return count;
    }
}  // namespace

TEST(FuzzReplay, EverySeedOfTheCorporaIsHandled)
{
    EXPECT_GT(replay("corpus"), 0u);
    for (const auto &[name, entry] : targets())
        EXPECT_FALSE(inputsOf("corpus", name).empty()) << "no seed corpus for " << name;
}

TEST(FuzzReplay, EveryInputAFuzzerFoundIsHandled) { replay("regressions"); }
