# Tests: one program per module; see README "Tests".
