"""doodles.world"""
