#pragma once

// Private: a reader of our own for the OctoMap binary format (.bt), run before liboctomap sees a file.
// liboctomap's node reader recurses once per inner node without a depth limit, so a stream of 0xFF bytes
// (every child an inner node) overflows the stack; it also trusts the header's sizes. This reader walks the same
// stream iteratively and refuses what liboctomap would choke on.

#include <cstddef>
#include <string>

#include "bgonav/world/InputLimits.h"

namespace bgonav::detail
{
    /** \brief What the header of a .bt file says. */
    struct OctoMapHeader
    {
        std::string id;
        unsigned long long size{0};  ///< nodes of the tree, inner and leaves
        double resolution{0.0};      ///< metres, the finest voxel
        std::size_t dataOffset{0};   ///< first byte of the node stream
    };

    /** \brief Parses the header as liboctomap does (first line, then `#` comments and `id`, `size`, `res` up to
        `data`). Throws InputError(file, field, ...) naming the header field that is missing or out of range. */
    OctoMapHeader readOctoMapHeader(const std::string &file, const std::string &bytes, const InputLimits &limits);

    /** \brief Walks the node stream from header.dataOffset: two bytes per inner node, two bits per child (low bit
        first: 1 free leaf, 2 occupied leaf, 3 inner node, 0 none), depth first. Throws InputError(file, "data", ...)
        when an inner node lies at the tree's maximal depth (16) or deeper, when the stream ends inside the
        tree, or when the node count differs from header.size. */
    void checkOctoMapNodes(const std::string &file, const std::string &bytes, const OctoMapHeader &header);
}  // namespace bgonav::detail
