# roughcool::compare — theory against simulation (diagnostics and reports).
