# The tracked objects of one stereo frame, stamped with the image time.
std_msgs/Header header
TrackedObject[] objects
