"""The plain MuJoCo step loop (write data.ctrl, call mj_step) and the result it returns.
"""
