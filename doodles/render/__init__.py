"""doodles.render"""
