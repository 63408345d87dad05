#pragma once

#include <string>

namespace bgonav
{
    /** \brief `git describe --always --dirty --abbrev=7` of the working tree that contains dir (results name the
        commit that made them); empty when git or a repository is not there. Ends in "-dirty" when the tree had
        uncommitted changes. */
    std::string gitDescribe(const std::string &dir);
}  // namespace bgonav
