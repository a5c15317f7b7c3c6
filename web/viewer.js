// SimRip viewer
