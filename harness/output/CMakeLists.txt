# bgonav::output: the writers shared by the tool, the experiments and the benchmarks: JSON results, SVG
# pictures and the build's `git describe`.
bgonav_add_library(output PUBLIC_DEPS bgonav::runners nlohmann_json::nlohmann_json)
