# hw: see the subfolders.
