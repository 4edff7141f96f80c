# sim: see the subfolders.
