# bgonav::experiments: the thesis experiments T1-T6 that `bgonav reproduce` runs, and their report
# (results.json, results.md, figures).
bgonav_add_library(experiments PUBLIC_DEPS bgonav::output PRIVATE_DEPS nlohmann_json::nlohmann_json)
