# An axis-aligned box in the rectified left image, e.g. a detected person [px].
float32 x        # left edge [px]
float32 y        # top edge [px]
float32 width    # [px]
float32 height   # [px]
float32 score    # detector confidence in [0, 1]
