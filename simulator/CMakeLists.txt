# simulator: see README
