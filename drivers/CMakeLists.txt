# drivers: see the subfolders.
