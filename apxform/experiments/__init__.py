"""The thesis's search-and-rescue experiments (section 5.2, Tables 5.7-5.9).

``world`` (victims, drowning, camera, buoys, radio range) ->
``environment`` (the world over a vehicle back-end: ``fleet`` in-process, or the
MAVLink bridge) -> ``runner`` (one mission on the reference interpreter, or a whole
table on worker processes) -> ``stats`` and ``report`` (the thesis's statistics,
tables, CSV/JSON/PNG). ``scenarios`` holds the tables' rows, ``agents`` sets a
row's lifetimes and approach on ``examples/sar/``, ``project`` the environments
``apxform run`` uses for those projects.
"""
