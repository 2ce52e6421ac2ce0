"""What a run leaves behind: the rerun recording (the only rerun user), the paper-style figure, the
video, and the saved arrays.
"""
