# hls: see the subfolders.
