"""doodles.motion"""
