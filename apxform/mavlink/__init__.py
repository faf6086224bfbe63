"""MAVLink shim: agent actions and percepts to a flight controller."""
