# roughcool::sim — event-driven simulator (issue 4). Depends on theory's collision rule only.
