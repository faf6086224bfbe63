// Flying an ArduCopter in GUIDED mode with the MAVLink manifest's actions
// (apxform/mavlink/manifests/arducopter.ini). Included by the scout and the
// rescuers of the search-and-rescue mission.
//
// Positions are in the mission frame of the thesis's Gazebo world: metres,
// x east, y north, z up, origin at the scout's take-off point. The SAR world
// converts them to and from each vehicle's own local NED frame.

tolerance(0.5).   // metres: close enough to a setpoint, on each axis

airborne :- state("GUIDED", _, true) & landed(false).
at(X, Y, Z) :- local_pos(PX, PY, PZ) & tolerance(D) &
    math.abs(PX - X) <= D & math.abs(PY - Y) <= D & math.abs(PZ - Z) <= D.

+!take_off(_) : airborne.
+!take_off(Z) <-
    set_mode("GUIDED");
    arm_motors(true);
    takeoff(Z);
    !climb(Z).

+!climb(Z) : altitude(A) & A >= Z - 0.3.
+!climb(Z) <- .wait(100); !climb(Z).

// Stream the setpoint at 5 Hz until the vehicle is there, as the thesis's agents did.
+!go(X, Y, Z) : at(X, Y, Z).
+!go(X, Y, Z) <- setpoint_local(X, Y, Z); .wait(200); !go(X, Y, Z).

+!land_here <- land; !touch_down.

+!touch_down : landed(true).
+!touch_down <- .wait(200); !touch_down.
