# an explicit key (no 1024-character limit, unlike a plain key)
? stereo.blok_size
: 5
