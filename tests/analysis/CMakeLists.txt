# SimRip tests — analysis/ (being built)
