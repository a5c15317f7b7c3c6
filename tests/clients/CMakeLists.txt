# SimRip tests — the clients (being built)
