"""Messages <-> core types, one module per message family (``*_msgs``), and the stamps, frames
and transforms they share (stamps_frames).
"""
