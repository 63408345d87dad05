// libFuzzer entry point: bgonav::fuzz::movingAiProblems (tests/fuzz/FuzzInputs.h).
#include "../FuzzInputs.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    return bgonav::fuzz::movingAiProblems(data, size);
}
