# pvpython tests (added below)
