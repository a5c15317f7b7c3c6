# SimRip tests — the viewer page in a real browser (being built)
