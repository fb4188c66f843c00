#pragma once
// `hatch compare A.svg B.svg [--tolerance T] [--diff-png F]`: argv[0] is "compare".
// Exit codes: 0 within tolerance, 1 beyond it, 2 unreadable input or bad usage.
int runCompare(int argc, char** argv);
