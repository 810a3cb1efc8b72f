# Everything the find-landmark SIs made of one camera frame (the identified-landmark buffer, L3335),
# published once per frame processed, also when nothing was found.
Header header                         # stamp: the camera frame's; frame_id: base_footprint
LandmarkIdentification[] identified   # what was identified, in no particular order
string[] active                       # landmarks whose SI is out of hibernation (within its activation criteria, L3284)
string[] searched                     # of those, the ones the Expecter gave a window in the image, looked for in it
sensor_msgs/RegionOfInterest[] windows  # the Expecter's window for each of searched, in its order (pixels, processed image)
string[] missed                       # of those, the ones the Expecter put in view that were not found
string[] rejected                     # of those, the ones whose lines were where the map says they cannot be (contradictions)
bool widened                          # the windows were widened (the robot is lost, L3257)
