// Line 4 lacks its semicolon.
Point(1) = {0, 0, 0, 0.5};
Point(2) = {1, 0, 0, 0.5};
Point(3) = {1, 1, 0, 0.5}
Point(4) = {0, 1, 0, 0.5};
