Header header
Door[] doors                          # every door found so far, oldest first
