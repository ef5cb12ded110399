"""The fuzz soak: seeded mutations of course files and of the other formats, each read in a
supervised child process so that crashes and hangs are counted (`make fuzz`)."""
