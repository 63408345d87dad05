// The end of results.md: the markdown fragments that the separate benchmark programs (benchmarks/*.cpp) write
// into the same output folder, copied verbatim under a heading of their own. `bgonav reproduce` does not run
// those programs (they take far longer than T1-T6); each fragment's first line names the command and commit
// that wrote it, and a missing fragment is reported with the command that makes it.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "bgonav/harness/Reproduce.h"

namespace bgonav::reproduce
{
    namespace
    {
        namespace fs = std::filesystem;

        std::string readFile(const fs::path &file)
        {
            std::ifstream in(file);
            std::ostringstream text;
            text << in.rdbuf();
            return text.str();
        }
    }  // namespace

    std::vector<Fragment> benchmarkFragments(const std::string &outDir)
    {
        const std::string dir = outDir.empty() ? "." : outDir;
        // Each benchmark writes its file into the output folder; the command names that file there.
        auto fragment = [&dir](const std::string &file, const std::string &title, const std::string &program)
        { return Fragment{file, title, program + " --out " + dir + "/" + file}; };
        return {
            fragment("public_maps.md", "Public maps (Moving AI): global planners against the optimal lengths",
                     "public_maps_benchmark --problems 100"),
            fragment("voxel_maps.md", "Public 3D maps (Moving AI voxels, an OctoMap forest): global planners in 3D",
                     "voxel_maps_benchmark --problems 100"),
            fragment("scaling.md", "Scaling: time and memory as the map and the number of obstacles grow",
                     "scaling_benchmark"),
            fragment("anytime.md", "Anytime: time to a path near the best known length",
                     "anytime_benchmark --runs 15"),
            fragment("anytime_heldout.md", "Anytime on held-out problems: the large-map setting where it was not chosen",
                     "anytime_benchmark --held-out --runs 15"),
            fragment("anytime_validation.md", "Anytime on validation maps: no first-solution setting was chosen on them (anytime_growth was, on Berlin_0_256)",
                     "anytime_benchmark --validation --runs 15"),
            fragment("anytime_3d.md", "Anytime on the public 3D maps",
                     "anytime_benchmark --3d --runs 15"),
            // Queries whose 15-run verdict is left to chance (a planner within 5 % in about half of its runs,
            // or an interval holding 1) measured again with more runs (docs/benchmarking.md).
            fragment("anytime_100runs_t2.md", "Anytime, 100 runs: T2",
                     "anytime_benchmark --problem T2 --runs 100"),
            fragment("anytime_100runs_t3.md", "Anytime, 100 runs: T3",
                     "anytime_benchmark --problem T3 --runs 100"),
            fragment("anytime_100runs_den312d.md", "Anytime, 100 runs: den312d (53,3)->(62,78)",
                     "anytime_benchmark --problem '(53,3)' --runs 100"),
            fragment("anytime_100runs_den312d_2.md", "Anytime, 100 runs: den312d (55,8)->(64,77)",
                     "anytime_benchmark --problem '(55,8)' --runs 100"),
            fragment("anytime_100runs_arena2_1.md", "Anytime, 100 runs: the held-out arena2 query (258,203)->(6,97)",
                     "anytime_benchmark --held-out --problem '(258,203)' --runs 100"),
            fragment("anytime_100runs_arena2_2.md", "Anytime, 100 runs: the held-out arena2 query (268,190)->(1,112)",
                     "anytime_benchmark --held-out --problem '(268,190)' --runs 100"),
            fragment("anytime_100runs_ar0011sr.md", "Anytime, 100 runs: the held-out AR0011SR query (184,164)->(460,186)",
                     "anytime_benchmark --held-out --problem '(184,164)' --runs 100"),
            fragment("anytime_200runs_ar0011sr.md", "Anytime, 200 runs: the held-out AR0011SR query (184,164)->(460,186)",
                     "anytime_benchmark --held-out --problem '(184,164)' --runs 200"),
            fragment("anytime_100runs_berlin_1.md", "Anytime, 100 runs: the Berlin_0_256 validation query (255,237)->(0,181)",
                     "anytime_benchmark --validation --problem '(255,237)' --runs 100"),
            fragment("anytime_100runs_berlin.md", "Anytime, 100 runs: the Berlin_0_256 validation query (22,6)->(253,255)",
                     "anytime_benchmark --validation --problem '(22,6)->(253,255)' --runs 100"),
            fragment("anytime_100runs_forest0_1.md", "Anytime, 100 runs: the forest0 3D query (3.54,4.32,1.00)->(-3.72,-3.57,1.00)",
                     "anytime_benchmark --3d --problem '(3.54,4.32,1.00)' --runs 100"),
            fragment("anytime_100runs_forest0.md", "Anytime, 100 runs: the forest0 3D query (-4.42,-3.74,1.00)->(2.55,4.28,1.00)",
                     "anytime_benchmark --3d --problem '(-4.42,-3.74,1.00)' --runs 100"),
        };
    }

    std::string fragmentsMarkdown(const std::string &outDir)
    {
        std::ostringstream md;
        for (const Fragment &f : benchmarkFragments(outDir))
        {
            md << "\n## " << f.title << "\n\n";
            const fs::path file = fs::path(outDir.empty() ? "." : outDir) / f.file;
            if (!fs::is_regular_file(file))
            {
                md << "`" << f.file << "` is missing: run `" << f.command
                   << "` (the program is in the build's bin/ folder) and re-run `bgonav reproduce`.\n";
                continue;
            }
            std::string text = readFile(file);
            md << "Included verbatim from `" << f.file
               << "`, written by a separate benchmark program that `bgonav reproduce` does not run";
            md << (text.find("Generated by `") == std::string::npos
                       ? "; the fragment does not say which command wrote it (regenerate it with `" + f.command + "`)"
                       : std::string("; its first line names the command and commit"))
               << ".\n\n";
            if (!text.empty() && text.back() != '\n')
                text += '\n';
            md << text;
        }
        return md.str();
    }
}  // namespace bgonav::reproduce
