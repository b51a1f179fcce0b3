"""The app's screens: one module per screen, one job each."""
