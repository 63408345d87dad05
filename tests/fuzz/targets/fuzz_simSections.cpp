// libFuzzer entry point: bgonav::fuzz::simSections (tests/fuzz/FuzzInputs.h).
#include "../FuzzSimInputs.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    return bgonav::fuzz::simSections(data, size);
}
