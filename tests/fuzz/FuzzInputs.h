#pragma once

// The parsers under fuzzing, each fed one input as the file(s) it reads. Shared by the libFuzzer targets
// (targets/, built with -DBGONAV_BUILD_FUZZERS=ON and clang) and by the ctest replay of the corpora and of every
// input a fuzzer found (ReplayTest.cpp), so that a regression input runs through exactly the code that failed.
//
// An input may be refused only with bgonav::InputError (the tool's clear one-line error); any other exception, a
// crash or a sanitizer report is a finding.

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include <unistd.h>

#include "bgonav/world/Errors.h"
#include "bgonav/world/OccupancyGrid.h"
#include "bgonav/world/ProblemFiles.h"
#include "bgonav/world/Scenario.h"
#include "bgonav/world/VoxelGrid.h"

namespace bgonav::fuzz
{
    /** \brief A folder of this process under /tmp for the files one input becomes (reused by every input). */
    inline const std::string &scratchFolder()
    {
        static const std::string folder = [] {
            std::string pattern = "/tmp/bgonav_fuzz_" + std::to_string(::getpid()) + "_XXXXXX";
            const char *made = ::mkdtemp(pattern.data());
            return made ? std::string(made) : std::string("/tmp");
        }();
        return folder;
    }

    inline std::string writeScratch(const std::string &name, const std::string &bytes)
    {
        const std::string file = scratchFolder() + "/" + name;
        std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
        return file;
    }

    /** \brief Runs `parse` and swallows the InputError a bad input must end with; anything else propagates. */
    template <class Parse>
    int refusedOnlyWithInputError(Parse parse)
    {
        try
        {
            parse();
        }
        catch (const InputError &)
        {
        }
        return 0;
    }

    /** \brief Small limits, so that an input within them is cheap to load and the fuzzer explores instead of
        allocating: the checks against the limits are what is under test, not the machine's memory. */
    inline std::string fuzzLimits() { return "limits: {max_cells: 1e5, max_steps: 1e4, max_boxes: 1000}\n"; }

    /** \brief A whole scenario file (the fuzzer's bytes), with a Moving AI map beside it that it may name. */
    inline int scenario(const std::uint8_t *data, std::size_t size)
    {
        writeScratch("m.map", "type octile\nheight 4\nwidth 4\nmap\n....\n.@@.\n....\n....\n");
        // The small limits first: a `limits:` of the input's own is then a duplicate key, so it cannot raise them.
        const std::string file =
            writeScratch("scenario.yaml", fuzzLimits() + std::string(reinterpret_cast<const char *>(data), size));
        return refusedOnlyWithInputError([&] { loadScenario(file); });
    }

    /** \brief A ROS map: the bytes up to the first NUL are the map's YAML (image: m.pgm), the rest its PGM. */
    inline int rosMap(const std::uint8_t *data, std::size_t size)
    {
        const std::string bytes(reinterpret_cast<const char *>(data), size);
        const std::size_t split = bytes.find('\0');
        const std::string yaml = split == std::string::npos ? bytes : bytes.substr(0, split);
        writeScratch("m.pgm", split == std::string::npos ? std::string() : bytes.substr(split + 1));
        const std::string file = writeScratch("m.yaml", yaml);
        InputLimits limits;
        limits.maxCells = 1e5;
        return refusedOnlyWithInputError([&] { loadRosMap(file, limits); });
    }

    inline int movingAiMap(const std::uint8_t *data, std::size_t size)
    {
        const std::string file = writeScratch("m.map", std::string(reinterpret_cast<const char *>(data), size));
        InputLimits limits;
        limits.maxCells = 1e5;
        return refusedOnlyWithInputError([&] { mergeOccupiedCells(loadMovingAiMap(file, 1.0, limits)); });
    }

    inline int warframeMap(const std::uint8_t *data, std::size_t size)
    {
        const std::string file = writeScratch("m.3dmap", std::string(reinterpret_cast<const char *>(data), size));
        InputLimits limits;
        limits.maxCells = 1e5;
        return refusedOnlyWithInputError([&] { mergeOccupiedVoxels(loadWarframeMap(file, 1.0, limits)); });
    }

    inline int octoMap(const std::uint8_t *data, std::size_t size)
    {
        const std::string file = writeScratch("m.bt", std::string(reinterpret_cast<const char *>(data), size));
        InputLimits limits;
        limits.maxCells = 1e5;
        return refusedOnlyWithInputError([&] { mergeOccupiedVoxels(loadOctoMap(file, limits)); });
    }

    /** \brief A Moving AI problem file (`.scen`), checked against a small map as a benchmark would, both as cell
        centres and as any-angle corners. */
    inline int movingAiProblems(const std::uint8_t *data, std::size_t size)
    {
        static const OccupancyGrid grid = loadMovingAiMap(
            writeScratch("p.map", "type octile\nheight 4\nwidth 4\nmap\n....\n.@@.\n....\n....\n"), 1.0);
        const std::string file = writeScratch("m.scen", std::string(reinterpret_cast<const char *>(data), size));
        return refusedOnlyWithInputError([&] {
            const std::vector<GridProblem> problems = loadMovingAiProblems(file);
            requireProblemsOnGrid(problems, grid, file, GridPoints::CellCorners);
            requireProblemsOnGrid(problems, grid, file, GridPoints::CellCentres);
        });
    }

    /** \brief A Moving AI voxel problem file (`.3dscen`), checked against a small voxel map. */
    inline int warframeProblems(const std::uint8_t *data, std::size_t size)
    {
        static const VoxelGrid grid = loadWarframeMap(writeScratch("p.3dmap", "voxel 4 4 4\n1 1 1\n2 2 2\n"), 1.0);
        const std::string file = writeScratch("m.3dscen", std::string(reinterpret_cast<const char *>(data), size));
        return refusedOnlyWithInputError(
            [&] { requireProblemsInVoxels(loadWarframeProblems(file), grid, file); });
    }

}  // namespace bgonav::fuzz
