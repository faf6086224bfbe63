!start.
!!spawn(1).
