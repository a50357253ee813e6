"""doodles.sketch"""
