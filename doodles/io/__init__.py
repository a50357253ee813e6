"""doodles.io"""
