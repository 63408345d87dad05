#include "OctoMapStream.h"

#include <cmath>
#include <sstream>
#include <vector>

#include "bgonav/world/TextFile.h"
#include "bgonav/world/Errors.h"

namespace bgonav::detail
{
    namespace
    {
        /** liboctomap's keys are 16 bits: leaves lie at depth 16 at most, inner nodes above it. */
        constexpr int kTreeDepth = 16;

        std::string nextLine(const std::string &bytes, std::size_t &pos)
        {
            const std::size_t end = bytes.find('\n', pos);
            const std::size_t stop = end == std::string::npos ? bytes.size() : end;
            std::string line = bytes.substr(pos, stop - pos);
            pos = end == std::string::npos ? bytes.size() : end + 1;
            if (!line.empty() && line.back() == '\r')
                line.pop_back();
            return line;
        }

        /** \brief Parses the next word of `words` whole into `out` with `parse` (std::stod-like); returns the word,
            or "" when it is missing, malformed or only partly a number. */
        template <class T, class Parse>
        std::string wholeWord(std::istringstream &words, Parse parse, T &out)
        {
            std::string value;
            words >> value;
            std::size_t used = 0;
            try
            {
                if (!value.empty())
                    out = parse(value, &used);
            }
            catch (const std::exception &)
            {
                used = 0;
            }
            return !value.empty() && used == value.size() ? value : std::string();
        }
    }  // namespace

    OctoMapHeader readOctoMapHeader(const std::string &file, const std::string &bytes, const InputLimits &limits)
    {
        OctoMapHeader header;
        std::size_t pos = 0;
        nextLine(bytes, pos);  // the magic first line, checked by the caller
        bool haveSize = false, haveRes = false, haveData = false;
        while (pos < bytes.size() && !haveData)
        {
            const std::string line = nextLine(bytes, pos);
            std::istringstream words(line);
            std::string key;
            if (!(words >> key) || key[0] == '#')
                continue;
            if (key == "data")
                haveData = true;
            else if (key == "id")
                words >> header.id;
            else if (key == "size")
            {
                const std::string value = wholeWord(words, [](const std::string &v, std::size_t *used) {
                    return v[0] == '-' ? (*used = 0, 0ULL) : std::stoull(v, used);
                }, header.size);
                if (value.empty())
                    throw InputError(file, "size", "expected a node count, found '" + line.substr(4) + "'");
                haveSize = true;
            }
            else if (key == "res")
            {
                const std::string value = wholeWord(words, [](const std::string &v, std::size_t *used) {
                    return std::stod(v, used);
                }, header.resolution);
                if (value.empty())
                    throw InputError(file, "res", "expected a resolution in metres, found '" + line.substr(3) + "'");
                requireCellSize(file, "res", header.resolution);
                haveRes = true;
            }
        }
        if (!haveData)
            throw InputError(file, "data", "the header has no 'data' line (truncated or not an OctoMap tree)");
        if (header.id != "OcTree" && header.id != "1")
            throw InputError(file, "id", "expected 'id OcTree', found '" + header.id + "'");
        if (!haveSize)
            throw InputError(file, "size", "missing from the header");
        if (!haveRes)
            throw InputError(file, "res", "missing from the header");
        requireWithinLimit(file, "size", "tree nodes", double(header.size), limits.maxCells, "max_cells");
        header.dataOffset = pos;
        return header;
    }

    void checkOctoMapNodes(const std::string &file, const std::string &bytes, const OctoMapHeader &header)
    {
        if (header.size == 0)
            return;
        std::vector<int> pending{0};  // depths of the inner nodes still to read, the next one last
        unsigned long long nodes = 1;
        std::size_t pos = header.dataOffset;
        while (!pending.empty())
        {
            const int depth = pending.back();
            pending.pop_back();
            if (pos + 2 > bytes.size())
                throw InputError(file, "data", "truncated: the node stream ends at byte " + std::to_string(bytes.size()) +
                                                   " inside the tree");
            const unsigned bits = unsigned(static_cast<unsigned char>(bytes[pos])) |
                                  unsigned(static_cast<unsigned char>(bytes[pos + 1])) << 8;
            pos += 2;
            // liboctomap reads the children of an inner node in order 0..7 right after its own two bytes.
            std::vector<int> inner;
            for (int child = 0; child < 8; ++child)
            {
                const unsigned code = (bits >> (2 * child)) & 3u;
                if (code == 0)
                    continue;
                ++nodes;
                if (code == 3)
                {
                    if (depth + 1 >= kTreeDepth)
                        throw InputError(file, "data", "an inner node at depth " + std::to_string(depth + 1) +
                                                           " (byte " + std::to_string(pos - 2) + "): an OctoMap tree is " +
                                                           std::to_string(kTreeDepth) + " levels deep at most");
                    inner.push_back(depth + 1);
                }
            }
            if (nodes > header.size)
                throw InputError(file, "size", "the node stream holds more than the header's " +
                                                   std::to_string(header.size) + " nodes");
            pending.insert(pending.end(), inner.rbegin(), inner.rend());
        }
        if (nodes != header.size)
            throw InputError(file, "size", "the header says " + std::to_string(header.size) + " nodes, the stream holds " +
                                               std::to_string(nodes));
    }
}  // namespace bgonav::detail
