# People boxes of one left image, stamped with that image's time: dynobs's optional people-box
# input (a detector of your own instead of the built-in one).
std_msgs/Header header
ImageBox[] boxes
