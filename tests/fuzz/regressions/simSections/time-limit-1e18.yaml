sim: {time_limit: 1e18}
