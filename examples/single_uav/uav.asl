// Single-UAV mission (thesis section 5.1.2): take off, fly to a waypoint,
// return home, land. Actions and percepts are those of the default manifest
// apxform/mavlink/manifests/arducopter.ini.

waypoint(-27.603683, -48.518052).   // the thesis's waypoint, about 110 m from home
cruise_altitude(20).                // metres above home

// The bridge perceives state(Mode, Connected, Armed) once the first heartbeat arrives.
connected :- state(_, true, _).
close_to(Lat, Lon) :- global_pos(X, Y) & math.abs(X - Lat) < 0.00001 & math.abs(Y - Lon) < 0.00001.

!mission.

+!mission : connected & home_pos(_, _) <-
    .print("connected, home known: starting the mission");
    !take_off;
    !fly_to_waypoint;
    !return_home;
    !land.
+!mission <- .wait(200); !mission.

+!take_off : cruise_altitude(Alt) <-
    !guided;
    !arm;
    takeoff(Alt);
    .print("taking off to ", Alt, " m");
    !reach_altitude(Alt).

// A real ArduCopter refuses GUIDED and arming until its EKF and pre-arm checks
// settle; the refusal's STATUSTEXT comes back as reason(Kind("Text")).
+!guided <- set_mode("GUIDED"); .print("mode GUIDED").
-!guided[reason(Why)] <- .print("GUIDED refused: ", Why, "; again in 2 s"); .wait(2000); !guided.

+!arm <- arm_motors(true); .print("motors armed").
-!arm[reason(Why)] <- .print("arming refused: ", Why, "; again in 2 s"); .wait(2000); !arm.

+!reach_altitude(Alt) : altitude(A) & A >= Alt * 0.95 <- .print("reached ", Alt, " m").
+!reach_altitude(Alt) <- .wait(500); !reach_altitude(Alt).

+!fly_to_waypoint : waypoint(Lat, Lon) & cruise_altitude(Alt) <-
    .print("flying to the waypoint ", Lat, ", ", Lon);
    setpoint(Lat, Lon, Alt);
    !arrive(Lat, Lon);
    .print("waypoint reached").

+!return_home : home_pos(Lat, Lon) & cruise_altitude(Alt) <-
    .print("returning home");
    setpoint(Lat, Lon, Alt);
    !arrive(Lat, Lon);
    .print("over home").

+!arrive(Lat, Lon) : close_to(Lat, Lon).
+!arrive(Lat, Lon) <- .wait(500); !arrive(Lat, Lon).

+!land <-
    land;
    .print("landing");
    !touch_down;
    .print("landed and disarmed: mission complete");
    .stopMAS.

+!touch_down : landed(true) & state(_, _, false).
+!touch_down <- .wait(500); !touch_down.

-!mission[reason(Why)] <- .print("mission failed: ", Why); .stopMAS.
-!mission <- .print("mission failed"); .stopMAS.
