"""Bundled data: specs (.hltl), worlds and scenarios (YAML). Read via importlib.resources."""
