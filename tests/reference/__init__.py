"""Plain, obviously right references the tests compare the fast code with (no dragon_mj numerics inside,
except the path a march walks): the scalar coil-in chain, an arc-length march along any path, and the exact
signed distance of two rectangles."""
