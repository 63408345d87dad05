// libFuzzer entry point: bgonav::fuzz::warframeProblems (tests/fuzz/FuzzInputs.h).
#include "../FuzzInputs.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    return bgonav::fuzz::warframeProblems(data, size);
}
