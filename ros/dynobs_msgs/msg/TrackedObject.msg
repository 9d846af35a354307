# One object that dynobs tracks: a cluster of the classified cloud with its track, or a moving
# track predicted through an occlusion (lost). Values in the header's frame, the world frame.
uint8 STATIC=0
uint8 DYNAMIC=1
uint8 UNCERTAIN=2
uint8 PERSON=3

int32 id                        # track id, unique over the run
uint8 object_class              # STATIC, DYNAMIC, UNCERTAIN or PERSON
geometry_msgs/Point position    # x-y: the Kalman estimate of a moving object, else the centroid; z: the centroid's [m]
geometry_msgs/Vector3 velocity  # the Kalman estimate of a moving object, else zero [m/s]
# Covariance of the constant-velocity Kalman state (x, y, vx, vy), row-major [m^2, m^2/s,
# m^2/s^2]; all zero for an object without a filter (static, uncertain).
float64[16] covariance
geometry_msgs/Point box_min     # axis-aligned 3-D box of the cluster's points [m]
geometry_msgs/Point box_max
uint32 point_count              # points of the cluster in the filtered cloud (0 when lost)
bool lost                       # not seen this frame: predicted by its Kalman filter
